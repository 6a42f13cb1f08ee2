#pragma once
// The 1996 RL-Interface's Sensation and Action: empty polymorphic bases.
// Concrete types are whatever an agent and an environment agree on; the
// project's own environments and agents use RealSensation / RealAction
// (real_vector.h).

namespace rli {

class Sensation {
 public:
  Sensation() = default;
  virtual ~Sensation() = default;

 protected:
  // Copyable only by derived classes, so a Sensation is never sliced.
  Sensation(const Sensation&) = default;
  Sensation& operator=(const Sensation&) = default;
};

class Action {
 public:
  Action() = default;
  virtual ~Action() = default;

 protected:
  Action(const Action&) = default;
  Action& operator=(const Action&) = default;
};

// `#define TERMINAL_STATE 0` in rli.h: the null next sensation that ends a
// trial. Here it is a typed null pointer, passed to Agent::step.
inline constexpr const Sensation* TERMINAL_STATE = nullptr;

}  // namespace rli

#pragma once
/// \file
/// The 1996 RL-Interface's Sensation and Action: empty polymorphic bases.
/// Concrete types are whatever an agent and an environment agree on; the
/// project's own environments and agents use RealSensation / RealAction
/// (real_vector.h).

/// The RL-Interface and everything built on it: the 1996 protocol (Agent,
/// Environment, Simulation, Sensation, Action), the real-vector sensations and
/// actions, the agents (SARSA with a CMAC, instance-based or case-based
/// approximator, and the LQR baseline) and the environments (the double
/// integrator and the pendulum swing-up) of Santamaria, Sutton & Ram (1997).
namespace rli {

/// What an environment tells an agent about its state: the 1996 base class.
///
/// Empty and polymorphic: an agent downcasts to the type its environment
/// sends (RealSensation for this project's environments).
class Sensation {
 public:
  Sensation() = default;
  virtual ~Sensation() = default;

 protected:
  /// Copyable only by derived classes, so a Sensation is never sliced.
  Sensation(const Sensation&) = default;
  /// Copy assignment, for derived classes only (see the copy constructor).
  Sensation& operator=(const Sensation&) = default;
};

/// What an agent sends an environment: the 1996 base class.
///
/// Empty and polymorphic, like Sensation: an environment downcasts to the type
/// it accepts (RealAction for this project's environments).
class Action {
 public:
  Action() = default;
  virtual ~Action() = default;

 protected:
  /// Copyable only by derived classes, so an Action is never sliced.
  Action(const Action&) = default;
  /// Copy assignment, for derived classes only.
  Action& operator=(const Action&) = default;
};

/// `#define TERMINAL_STATE 0` in rli.h: the null next sensation that ends a
/// trial. Here it is a typed null pointer, passed to Agent::step.
inline constexpr const Sensation* TERMINAL_STATE = nullptr;

}  // namespace rli

#pragma once
// A progress line on stderr: rewritten in place on a terminal, printed at
// most every few seconds otherwise (logs, CI).

#include <string>

#include "experiments/lib/runner.h"

namespace rli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  void operator()(const Progress& p);
  void finish();
  void set_label(std::string label) { label_ = std::move(label); }

 private:
  std::string label_;
  bool tty_;
  double last_print_ = -1e9;
  bool dirty_ = false;
};

}  // namespace rli

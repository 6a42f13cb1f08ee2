#include "experiments/lib/progress.h"

#include <cstdio>
#include <unistd.h>

namespace rli {

ProgressLine::ProgressLine(std::string label) : label_(std::move(label)), tty_(isatty(2) != 0) {}

void ProgressLine::operator()(const Progress& p) {
  const bool complete = p.replications_done >= p.replications_total;
  if (!tty_ && !complete && p.elapsed_seconds - last_print_ < 5.0) return;
  last_print_ = p.elapsed_seconds;
  double eta = 0.0;
  if (p.replications_done > 0)
    eta = p.elapsed_seconds * (p.replications_total - p.replications_done) / p.replications_done;
  const int width = 20;
  const int filled = p.replications_total > 0 ? width * p.replications_done / p.replications_total : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "%s%-40s [%s] %d/%d replications  %.1fs elapsed  ~%.1fs left%s", tty_ ? "\r" : "",
               label_.c_str(), bar.c_str(), p.replications_done, p.replications_total, p.elapsed_seconds, eta,
               tty_ ? "\033[K" : "\n");
  dirty_ = tty_;
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (dirty_) std::fputc('\n', stderr);
  dirty_ = false;
}

}  // namespace rli

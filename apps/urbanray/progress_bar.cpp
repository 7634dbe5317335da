#include "apps/urbanray/progress_bar.h"

#include <cstdio>
#include <string>

#include <unistd.h>

namespace urbanray::cli {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), active_(isatty(fileno(stderr)) == 1) {}

ProgressBar::~ProgressBar() {
  if (active_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!active_ || total == 0) return;
  const int percent = static_cast<int>(100 * done / total);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%s [%s] %3d%% (%zu/%zu)", label_.c_str(), bar.c_str(), percent, done,
               total);
  std::fflush(stderr);
}

}  // namespace urbanray::cli

// A one-line progress bar on a terminal (stderr); silent when stderr is not a terminal, so
// logs and pipes stay clean.
#pragma once

#include <cstddef>
#include <string>

namespace urbanray::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();  // ends the line if one was drawn
  void update(std::size_t done, std::size_t total);
  bool active() const { return active_; }

 private:
  std::string label_;
  bool active_ = false;
  int last_percent_ = -1;
};

}  // namespace urbanray::cli

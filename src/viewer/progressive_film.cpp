#include "viewer/progressive_film.h"

#include "core/check.h"

namespace urbanray::viewer {

bool same_picture(const FrameRequest& a, const FrameRequest& b) {
  const render::Camera& p = a.camera;
  const render::Camera& q = b.camera;
  return p.eye == q.eye && p.look_at == q.look_at && p.up == q.up && p.fov_deg == q.fov_deg &&
         p.width == q.width && p.height == q.height && a.view == b.view;
}

ProgressiveFilm::ProgressiveFilm(int sample_cap) : sample_cap_(sample_cap) {
  UR_CHECK_GE(sample_cap, 1, "a progressive film takes at least one sample per pixel");
}

std::optional<std::uint64_t> ProgressiveFilm::begin_frame(const FrameRequest& request) {
  UR_CHECK(request.camera.width >= 1 && request.camera.height >= 1,
           "a frame has at least one pixel");
  if (!shown_ || !same_picture(*shown_, request)) {
    shown_ = request;
    film_ = render::ImageFilm(request.camera.width, request.camera.height);
    passes_ = 0;
    ++restarts_;
  }
  pass_pending_ = !complete();
  if (!pass_pending_) return std::nullopt;
  return static_cast<std::uint64_t>(passes_);
}

void ProgressiveFilm::pass_added() {
  UR_CHECK(pass_pending_, "a pass is added only after begin_frame asked for it");
  pass_pending_ = false;
  ++passes_;
}

}  // namespace urbanray::viewer

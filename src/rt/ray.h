// Rays and what they hit: the data every ray-tracing backend takes and returns.
#pragma once

#include <cstdint>
#include <limits>

#include "core/vec.h"

namespace urbanray::rt {

inline constexpr std::uint32_t kNoPatch = std::numeric_limits<std::uint32_t>::max();
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

// A ray origin + t * direction for t in [t_min, t_max]. direction need not be unit length;
// distances are then in units of |direction|.
struct Ray {
  Vec3f origin;
  Vec3f direction;
  float t_min = 0.0f;
  float t_max = kInfinity;
};

struct Hit {
  std::uint32_t patch_id = kNoPatch;  // kNoPatch: the ray hit nothing
  std::uint32_t primitive_id = kNoPatch;
  float distance = kInfinity;  // ray parameter t of the hit
  Vec2 face_uv_m;              // the hit point in its face's (u, v) coordinates
  bool front = false;          // true when the ray arrived from the face's normal side

  bool hit() const { return patch_id != kNoPatch; }
};

// How the rays of a batch relate, so a backend can pick its fastest path: camera rays of
// neighbouring pixels (listed in 4x4 tiles) are coherent; sampled hemisphere rays are not.
enum class Coherence : std::uint8_t { coherent, incoherent };

}  // namespace urbanray::rt

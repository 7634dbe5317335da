#include "viewfactor/hemisphere_sampling.h"

#include "viewfactor/hemisphere_batch.h"

namespace urbanray::viewfactor {

// Here, in a file compiled for the baseline instruction set, so that it is the very code
// every scalar caller of cosine_hemisphere_direction runs.
[[gnu::noinline]] Vec3 cosine_hemisphere_direction_reference(double u1, double u2,
                                                             const Vec3& tangent,
                                                             const Vec3& bitangent,
                                                             const Vec3& normal) {
  return cosine_hemisphere_direction(u1, u2, tangent, bitangent, normal);
}

}  // namespace urbanray::viewfactor

#include "scene/geographic_position.h"

#include <proj.h>

#include <cmath>

namespace urbanray::scene {

std::optional<GeographicPosition> geographic_position(const std::string& crs, const Vec3& point_m,
                                                      std::string& error) {
  PJ_CONTEXT* context = proj_context_create();
  proj_log_level(context, PJ_LOG_NONE);
  std::optional<GeographicPosition> result;
  PJ* transform = proj_create_crs_to_crs(context, crs.c_str(), "EPSG:4326", nullptr);
  if (transform == nullptr) {
    error = "PROJ does not know the coordinate reference system " + crs + " (" +
            proj_context_errno_string(context, proj_context_errno(context)) + ")";
  } else {
    // Longitude, latitude order whatever the CRS's axis order is.
    PJ* normalised = proj_normalize_for_visualization(context, transform);
    proj_destroy(transform);
    const PJ_COORD out =
        proj_trans(normalised, PJ_FWD, proj_coord(point_m.x, point_m.y, point_m.z, 0.0));
    if (std::isfinite(out.lp.lam) && std::isfinite(out.lp.phi) && std::abs(out.lp.phi) <= 90.0 &&
        out.lp.lam != HUGE_VAL) {
      result = GeographicPosition{out.lp.phi, out.lp.lam};
    } else {
      error = "PROJ cannot transform the point from " + crs + " to latitude and longitude";
    }
    proj_destroy(normalised);
  }
  proj_context_destroy(context);
  return result;
}

}  // namespace urbanray::scene

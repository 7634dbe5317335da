// Names of the surface kinds, as they appear in output tables ("wall", "roof", ...).
#include "mesh/face.h"

namespace urbanray::mesh {

std::string_view to_string(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::wall: return "wall";
    case SurfaceKind::roof: return "roof";
    case SurfaceKind::ground: return "ground";
    case SurfaceKind::free: return "free";
  }
  return "unknown";
}

}  // namespace urbanray::mesh

#include "materials/construction.h"

#include <cmath>
#include <string>

#include "core/input_error.h"

namespace urbanray::materials {

double Layer::diffusivity_m2_s() const { return conductivity_W_mK / heat_capacity_J_m3K(); }

double Layer::heat_capacity_J_m3K() const { return density_kg_m3 * specific_heat_J_kgK; }

double Construction::thickness_m() const {
  double sum_m = 0.0;
  for (const Layer& layer : layers) sum_m += layer.thickness_m;
  return sum_m;
}

double Construction::resistance_m2K_W() const {
  double sum = 0.0;
  for (const Layer& layer : layers) sum += layer.thickness_m / layer.conductivity_W_mK;
  return sum;
}

namespace {
void require_positive(double value, std::string_view construction, std::size_t index,
                      const char* attribute, const char* unit) {
  if (std::isfinite(value) && value > 0.0) return;
  throw InputError("construction \"" + std::string(construction) + "\", layer " +
                   std::to_string(index + 1) + " (counted from the outside): " + attribute + " = " +
                   std::to_string(value) + "; expected a positive number of " + unit);
}
}  // namespace

void validate(const Construction& construction, std::string_view name) {
  if (construction.layers.empty()) {
    throw InputError("construction \"" + std::string(name) +
                     "\": no layers; expected at least one layer, listed from the outside in");
  }
  for (std::size_t i = 0; i < construction.layers.size(); ++i) {
    const Layer& layer = construction.layers[i];
    require_positive(layer.thickness_m, name, i, "thickness", "metres");
    require_positive(layer.conductivity_W_mK, name, i, "conductivity", "W/(m K)");
    require_positive(layer.density_kg_m3, name, i, "density", "kg/m3");
    require_positive(layer.specific_heat_J_kgK, name, i, "specific heat", "J/(kg K)");
    if (layer.nodes < 0) {
      throw InputError("construction \"" + std::string(name) + "\", layer " +
                       std::to_string(i + 1) + ": nodes = " + std::to_string(layer.nodes) +
                       "; expected 0 (automatic) or a positive number of cells");
    }
  }
}

Construction brick_wall() {
  const Layer brick{0.1, 0.84, 1700.0, 800.0};
  const Layer mineral_wool{0.1, 0.040, 30.0, 1030.0};
  return Construction{{brick, mineral_wool, brick}};
}

Construction concrete_roof() {
  return Construction{{Layer{0.005, 0.23, 1100.0, 1000.0}, Layer{0.2, 2.0, 2400.0, 1000.0}}};
}

Construction asphalt_ground() {
  return Construction{{Layer{0.05, 0.70, 2100.0, 1000.0}, Layer{0.95, 1.5, 1500.0, 2000.0}}};
}

}  // namespace urbanray::materials

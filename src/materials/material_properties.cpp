#include "materials/material_properties.h"

#include <array>

#include "core/check.h"

namespace urbanray::materials {
namespace {

// Thermal properties: design values of ISO 10456:2007 Table 3 (and ISO 13370:2017 Table 1
// for soil) unless noted, as (thickness m, conductivity W/mK, density kg/m3, specific heat
// J/kgK).
Layer dense_concrete(double thickness_m) { return {thickness_m, 2.0, 2400.0, 1000.0}; }
Layer mineral_wool(double thickness_m) { return {thickness_m, 0.040, 30.0, 1030.0}; }
Layer gypsum_board() { return {0.0125, 0.25, 900.0, 1000.0}; }
// Clay or silt (ISO 13370: k = 1.5 W/mK, rho c = 3.0e6 J/m3K).
Layer soil(double thickness_m) { return {thickness_m, 1.5, 1500.0, 2000.0}; }

// A pitched or light roof: an outer skin over 0.15 m mineral wool and plasterboard.
Construction insulated_skin(Layer skin) { return {{skin, mineral_wool(0.15), gypsum_board()}}; }

// A painted finish: the paint has no thermal mass; it is on 0.2 m dense concrete.
Construction painted_concrete() { return {{dense_concrete(0.2)}}; }

// Double glazing: 6 mm soda-lime glass (ISO 10456: 1.0 W/mK, 2500 kg/m3, 750 J/kgK) either
// side of a 12 mm air gap given as a conducting layer of the gap's thermal resistance,
// 0.17 m2K/W (EN 673 order of magnitude for a 12 mm air gap with uncoated panes), i.e.
// k = 0.012 / 0.17 W/mK, with the heat capacity of air (1.2 kg/m3, 1006 J/kgK).
Construction double_glazing() {
  const Layer pane{0.006, 1.0, 2500.0, 750.0};
  const Layer gap{0.012, 0.012 / 0.17, 1.2, 1006.0};
  return {{pane, gap, pane}};
}

// Albedo and emissivity: T. R. Oke (1987), "Boundary Layer Climates", 2nd ed., Table 12.1
// (urban materials) and Table 1.1 (natural surfaces); a value inside the published range
// (its midpoint unless noted).
constexpr std::string_view kOkeUrban = "Oke (1987) Boundary Layer Climates, Table 12.1";
constexpr std::string_view kOkeNatural = "Oke (1987) Boundary Layer Climates, Table 1.1";

// Indexed like MaterialCatalog's sorted names.
std::array<MaterialProperties, 14> make_table() {
  return {{
      // asphalt: roads 0.05-0.20, 0.95.
      {0.12, 0.95, asphalt_ground(), kOkeUrban},
      // black paint: 0.02-0.15, 0.90-0.98.
      {0.08, 0.94, painted_concrete(), kOkeUrban},
      // clay_tile: roof tile 0.10-0.35, 0.90; clay tile 20 mm (ISO 10456 clay: 1.0 W/mK,
      // 2000 kg/m3, 800 J/kgK) over insulation.
      {0.22, 0.90, insulated_skin({0.02, 1.0, 2000.0, 800.0}), kOkeUrban},
      // concrete: walls 0.10-0.35, 0.71-0.90 (0.90 for weathered concrete).
      {0.22, 0.90, painted_concrete(), kOkeUrban},
      // glass: clear glass 0.08 for zenith angles < 40 deg, 0.87-0.92.
      {0.08, 0.90, double_glazing(), kOkeUrban},
      // granite: stone 0.20-0.35, 0.85-0.95; 0.3 m granite (ISO 10456: 2.8 W/mK,
      // 2600 kg/m3, 1000 J/kgK).
      {0.28, 0.90, {{{0.3, 2.8, 2600.0, 1000.0}}}, kOkeUrban},
      // grass: long 0.16 to short 0.26, 0.90-0.95; on soil (no evapotranspiration yet).
      {0.21, 0.93, {{soil(kGroundDepth_m)}}, kOkeNatural},
      // gravel: roofs of tar and gravel 0.08-0.18, 0.92; 50 mm gravel (ISO 10456 sand and
      // gravel: 2.0 W/mK, 1950 kg/m3, 1045 J/kgK) on the flat roof.
      {0.13, 0.92,
       {{{0.05, 2.0, 1950.0, 1045.0}, {0.005, 0.23, 1100.0, 1000.0}, dense_concrete(0.2)}},
       kOkeUrban},
      // metal_roof: corrugated iron 0.10-0.16, 0.13-0.28; 1 mm steel (ISO 10456: 50 W/mK,
      // 7800 kg/m3, 450 J/kgK) over insulation.
      {0.13, 0.20, insulated_skin({0.001, 50.0, 7800.0, 450.0}), kOkeUrban},
      // red_brick: brick 0.20-0.40, 0.90-0.92; 0.3 as QES uses.
      {0.30, 0.90, brick_wall(), kOkeUrban},
      // soil: dark wet 0.05 to light dry 0.40, 0.98-0.90.
      {0.17, 0.94, {{soil(kGroundDepth_m)}}, kOkeNatural},
      // tar_paper: roofs of tar and gravel 0.08-0.18, 0.92.
      {0.13, 0.92, concrete_roof(), kOkeUrban},
      // white paint: whitewash 0.50-0.90, 0.85-0.95; 0.85 as the thesis' white pigment.
      {0.85, 0.90, painted_concrete(), kOkeUrban},
      // wood: not in Oke's tables; taken as a coloured painted surface (red, brown, green
      // paints 0.20-0.35, 0.85-0.95). 25 mm softwood (ISO 10456: 0.13 W/mK, 500 kg/m3,
      // 1600 J/kgK) over insulation.
      {0.27, 0.90, insulated_skin({0.025, 0.13, 500.0, 1600.0}), kOkeUrban},
  }};
}

}  // namespace

const MaterialProperties& material_properties(MaterialId id) {
  static const std::array<MaterialProperties, 14> table = make_table();
  static_assert(std::tuple_size_v<decltype(table)> == 14);
  UR_CHECK(MaterialCatalog::builtin().names().size() == table.size(),
           "every built-in material has properties");
  UR_CHECK(id.index < table.size(), "material id within the catalog");
  return table[id.index];
}

Construction ground_construction(MaterialId id) {
  Construction construction = material_properties(id).construction;
  const double depth_m = construction.thickness_m();
  // 1 mm tolerance: a construction already reaching the depth keeps its layers as they are.
  if (depth_m < kGroundDepth_m - 1e-3) construction.layers.push_back(soil(kGroundDepth_m - depth_m));
  return construction;
}

}  // namespace urbanray::materials

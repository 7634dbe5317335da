// Pseudo-urban cities (thesis section 3.2.2 and its future work): building types (the thesis'
// "genres") given to buildings at random in set proportions, optionally restricted by rules on a
// building's height and footprint area. This is the algorithm alone, on plain numbers; the
// scene builder (city_builder.h) turns <cityConfiguration> and <buildingList> into its input.
// docs/scene-format.md ("Building types and pseudo-urban cities") states the rules for users.
//
// The steps:
//  1. Buildings with an explicit type keep it. The others form the pool; a pool building that
//     no type's rules admit keeps no type. The rest are the eligible buildings.
//  2. Target counts: the types share the eligible buildings in proportion to their
//     percentages by the largest-remainder (Hamilton) method: each gets the whole part of its
//     exact quota, and the buildings left over go one each to the types with the largest
//     fractional parts (exact ties drawn at random). The targets sum to the eligible count.
//  3. Rules can make targets impossible: a group of types may be admitted by fewer buildings
//     than their targets add up to. The most constrained such group (found as the types a
//     maximum flow from types to buildings cannot satisfy, the source side of its minimum
//     cut) then gets every building its types admit (fewer than it wants), shared among the
//     group by step 2 again; the other types share the remaining buildings by step 2 again,
//     so the group's shortfall passes to them in proportion to their percentages. Repeated
//     until every target can be met.
//  4. Drawing: types take their buildings most constrained first (fewest admitted buildings;
//     ties in the order given), each drawing uniformly at random among the unassigned buildings
//     it admits, skipping any building whose choice would leave the targets of the types after
//     it impossible (tracked with a feasible flow: O(classes) a draw in the common case).
// All random numbers come from SplitMix64 (core/split_mix64.h) seeded with `seed`: the same input
// and seed give the same assignment on every machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace urbanray::scene {

// Which buildings a type may go to: min <= value < max for every bound given (half-open, so
// "min_height_m 40" on one type and "max_height_m 40" on another split the buildings
// without overlap).
struct CityBuilding;

struct TypeRules {
  std::optional<double> min_height_m, max_height_m;
  std::optional<double> min_footprint_m2, max_footprint_m2;
  // On a city model's attributes (scene::BuildingAttributes): equal to the text given, or
  // min <= value < max. A building that lacks an attribute a rule names is not admitted.
  std::optional<std::string> function, roof_type;
  std::optional<double> min_year_of_construction, max_year_of_construction;
  std::optional<double> min_storeys_above_ground, max_storeys_above_ground;

  bool admits(double height_m, double footprint_area_m2) const;
  bool admits(const CityBuilding& building) const;
};

struct CityBuilding {
  double height_m = 0.0;
  double footprint_area_m2 = 0.0;
  // A type chosen for this building by name: kept, never replaced by a random one. In the
  // caller's numbering (CityTypeShare::type).
  std::optional<std::size_t> explicit_type;
  // A city model's attributes, for the rules on them.
  std::string function{}, roof_type{};  // empty when unknown
  std::optional<double> year_of_construction{}, storeys_above_ground{};
};

struct CityTypeShare {
  std::size_t type = 0;  // the caller's number for it (e.g. a building type's index); unique
  double percent = 0.0;  // > 0; the types' percentages sum to 100 (within 1e-6)
  TypeRules rules;
};

struct CityAssignment {
  // Per building, in input order: its explicit type, the type drawn for it, or nullopt
  // (none admitted it, or there are no types). In the caller's numbering.
  std::vector<std::optional<std::size_t>> type_of_building;
  // Per CityTypeShare, in input order: buildings given that type at random.
  std::vector<std::size_t> random_count;
  std::size_t explicit_count = 0;
  // Buildings without an explicit type that no type's rules admit.
  std::size_t eligible_for_none = 0;
};

// Checks (UR_CHECK) that percentages are positive and sum to 100 within 1e-6 and type
// numbers are unique: the scene builder reports those as input errors first.
CityAssignment assign_city(std::span<const CityBuilding> buildings,
                           std::span<const CityTypeShare> types, std::uint64_t seed);

// The largest-remainder (Hamilton) apportionment of `seats` among parties with these weights
// (> 0): whole parts of seats * w / sum(w), then one more seat each to the largest fractional
// parts. Fractional parts equal to within 1e-9 are ties, broken in the order of `tie_order`
// (a permutation of the party indices; pass a random one for a fair draw). Sums to `seats`.
std::vector<std::size_t> largest_remainder(std::size_t seats, std::span<const double> weights,
                                           std::span<const std::size_t> tie_order);

}  // namespace urbanray::scene

#include "scene/city_assignment.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "core/check.h"
#include "core/split_mix64.h"
#include "scene/type_share_flow.h"

namespace urbanray::scene {
namespace {

// Fractional parts are compared after rounding to this many parts of one, so that quotas
// that are equal on paper (e.g. 12.5 % of 17) but differ in the last bits tie.
constexpr double kRemainderResolution = 1e9;

// A random permutation of 0..n-1 (Fisher & Yates; Knuth, TAOCP vol. 2, 3.4.2, Algorithm P).
std::vector<std::size_t> random_permutation(std::size_t n, SplitMix64& random) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = n; i > 1; --i) {
    std::swap(order[i - 1], order[random.below(i)]);
  }
  return order;
}

// The buildings admitted by exactly the same types form a class; the flow works on classes.
struct BuildingClasses {
  std::vector<std::vector<bool>> admits;          // [type][class]
  std::vector<std::vector<std::size_t>> members;  // per class, building indices in input order
};

// Steps 2 and 3 of city_assignment.h: target counts that the rules allow, and the part of the
// type x class network each type and class belongs to after the splits.
struct Targets {
  std::vector<std::size_t> per_type;
  std::vector<std::size_t> part_of_type, part_of_class;
};

Targets feasible_targets(std::span<const CityTypeShare> types, const BuildingClasses& classes,
                         SplitMix64& random) {
  const std::size_t type_count = types.size(), class_count = classes.members.size();
  Targets result;
  result.per_type.assign(type_count, 0);
  result.part_of_type.assign(type_count, 0);
  result.part_of_class.assign(class_count, 0);

  // A part: some types and the classes only they share. The first is everything; each part
  // whose targets cannot be met splits into its blocking types with the classes they admit,
  // and the rest.
  struct Part {
    std::vector<std::size_t> types, classes;
  };
  std::vector<Part> pending(1);
  pending[0].types.resize(type_count);
  std::iota(pending[0].types.begin(), pending[0].types.end(), std::size_t{0});
  pending[0].classes.resize(class_count);
  std::iota(pending[0].classes.begin(), pending[0].classes.end(), std::size_t{0});
  std::size_t parts_done = 0;
  while (!pending.empty()) {
    const Part part = std::move(pending.back());
    pending.pop_back();
    if (part.types.empty()) continue;

    // Step 2 on this part: Hamilton targets over its buildings.
    std::vector<double> weights;
    for (const std::size_t g : part.types) weights.push_back(types[g].percent);
    std::vector<std::size_t> sizes;
    std::size_t seats = 0;
    for (const std::size_t k : part.classes) {
      sizes.push_back(classes.members[k].size());
      seats += classes.members[k].size();
    }
    const std::vector<std::size_t> tie_order = random_permutation(part.types.size(), random);
    const std::vector<std::size_t> targets = largest_remainder(seats, weights, tie_order);

    // Step 3: can they be met? A maximum flow on the part's own network says.
    std::vector<std::vector<bool>> admits(part.types.size(),
                                          std::vector<bool>(part.classes.size()));
    for (std::size_t i = 0; i < part.types.size(); ++i) {
      for (std::size_t j = 0; j < part.classes.size(); ++j) {
        admits[i][j] = classes.admits[part.types[i]][part.classes[j]];
      }
    }
    TypeShareFlow flow(admits);
    if (flow.maximise(targets, sizes) == seats) {
      for (std::size_t i = 0; i < part.types.size(); ++i) {
        result.per_type[part.types[i]] = targets[i];
        result.part_of_type[part.types[i]] = parts_done;
      }
      for (const std::size_t k : part.classes) result.part_of_class[k] = parts_done;
      ++parts_done;
      continue;
    }
    // The blocking types are a proper, non-empty subset, and the classes they admit a proper
    // subset (every class of a part is admitted by one of its types), so both halves are
    // smaller and the splitting ends.
    const std::vector<bool> blocking = flow.blocking_types();
    Part blocked, rest;
    for (std::size_t i = 0; i < part.types.size(); ++i) {
      (blocking[i] ? blocked : rest).types.push_back(part.types[i]);
    }
    for (std::size_t j = 0; j < part.classes.size(); ++j) {
      bool admitted = false;
      for (std::size_t i = 0; i < part.types.size(); ++i) admitted |= blocking[i] && admits[i][j];
      (admitted ? blocked : rest).classes.push_back(part.classes[j]);
    }
    UR_CHECK(!blocked.types.empty() && !rest.types.empty(), "a proper split of the types");
    pending.push_back(std::move(rest));
    pending.push_back(std::move(blocked));  // the most constrained first
  }
  return result;
}

}  // namespace

bool TypeRules::admits(double height_m, double footprint_area_m2) const {
  const auto within = [](double value, const std::optional<double>& low,
                         const std::optional<double>& high) {
    return (!low || value >= *low) && (!high || value < *high);
  };
  return within(height_m, min_height_m, max_height_m) &&
         within(footprint_area_m2, min_footprint_m2, max_footprint_m2);
}

bool TypeRules::admits(const CityBuilding& building) const {
  if (!admits(building.height_m, building.footprint_area_m2)) return false;
  if (function && building.function != *function) return false;
  if (roof_type && building.roof_type != *roof_type) return false;
  const auto within = [](const std::optional<double>& value, const std::optional<double>& low,
                         const std::optional<double>& high) {
    if (!low && !high) return true;
    return value && (!low || *value >= *low) && (!high || *value < *high);
  };
  return within(building.year_of_construction, min_year_of_construction,
                max_year_of_construction) &&
         within(building.storeys_above_ground, min_storeys_above_ground, max_storeys_above_ground);
}

std::vector<std::size_t> largest_remainder(std::size_t seats, std::span<const double> weights,
                                           std::span<const std::size_t> tie_order) {
  UR_CHECK_EQ(tie_order.size(), weights.size(), "one tie rank per party");
  std::vector<std::size_t> result(weights.size(), 0);
  if (weights.empty()) return result;
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  UR_CHECK_GT(total, 0, "positive weights");

  // Whole parts of the quotas, then the seats left over to the largest fractional parts.
  std::vector<long long> remainder_rank(weights.size());
  std::size_t given = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    UR_CHECK_GT(weights[i], 0, "positive weights");
    const double quota = static_cast<double>(seats) * weights[i] / total;
    const double whole = std::floor(quota);
    result[i] = static_cast<std::size_t>(whole);
    given += result[i];
    remainder_rank[i] = std::llround((quota - whole) * kRemainderResolution);
  }
  // The quotas sum to `seats` up to rounding, so the whole parts never exceed it and at most
  // one seat per party is left.
  UR_CHECK(given <= seats && seats - given <= weights.size(), "Hamilton leaves < 1 seat a party");
  std::vector<std::size_t> tie_rank(weights.size());
  for (std::size_t rank = 0; rank < tie_order.size(); ++rank) tie_rank[tie_order[rank]] = rank;
  std::vector<std::size_t> order(weights.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (remainder_rank[a] != remainder_rank[b]) return remainder_rank[a] > remainder_rank[b];
    return tie_rank[a] < tie_rank[b];
  });
  for (std::size_t i = 0; i < seats - given; ++i) result[order[i]] += 1;
  return result;
}

CityAssignment assign_city(std::span<const CityBuilding> buildings,
                           std::span<const CityTypeShare> types, std::uint64_t seed) {
  double percent_sum = 0;
  for (std::size_t g = 0; g < types.size(); ++g) {
    UR_CHECK(types[g].percent > 0 && types[g].percent <= 100, "percent in (0, 100]");
    percent_sum += types[g].percent;
    for (std::size_t h = 0; h < g; ++h) {
      UR_CHECK_NE(types[g].type, types[h].type, "each type listed once");
    }
  }
  UR_CHECK(types.empty() || std::abs(percent_sum - 100) <= 1e-6, "percentages sum to 100");

  SplitMix64 random(seed);
  CityAssignment result;
  result.type_of_building.assign(buildings.size(), std::nullopt);
  result.random_count.assign(types.size(), 0);

  // Step 1: explicit types stay; the pool's buildings are grouped by the types admitting
  // them (in order of first appearance, so the classes do not depend on anything but input).
  BuildingClasses classes;
  classes.admits.assign(types.size(), {});
  std::map<std::vector<bool>, std::size_t> class_of_admitters;
  for (std::size_t b = 0; b < buildings.size(); ++b) {
    const CityBuilding& building = buildings[b];
    if (building.explicit_type) {
      result.type_of_building[b] = building.explicit_type;
      ++result.explicit_count;
      continue;
    }
    std::vector<bool> admitters(types.size());
    for (std::size_t g = 0; g < types.size(); ++g) {
      admitters[g] = types[g].rules.admits(building);
    }
    if (std::find(admitters.begin(), admitters.end(), true) == admitters.end()) {
      ++result.eligible_for_none;
      continue;
    }
    const auto [it, inserted] = class_of_admitters.emplace(admitters, classes.members.size());
    if (inserted) {
      classes.members.emplace_back();
      for (std::size_t g = 0; g < types.size(); ++g) classes.admits[g].push_back(admitters[g]);
    }
    classes.members[it->second].push_back(b);
  }
  if (classes.members.empty()) return result;

  // Steps 2 and 3: targets the rules allow; a type keeps to the classes of its own part.
  const Targets targets = feasible_targets(types, classes, random);
  const std::size_t class_count = classes.members.size();
  std::vector<std::vector<bool>> admits = classes.admits;
  for (std::size_t g = 0; g < types.size(); ++g) {
    for (std::size_t k = 0; k < class_count; ++k) {
      admits[g][k] = admits[g][k] && targets.part_of_type[g] == targets.part_of_class[k];
    }
  }
  std::vector<std::size_t> remaining(class_count);
  for (std::size_t k = 0; k < class_count; ++k) remaining[k] = classes.members[k].size();
  TypeShareFlow flow(admits);
  UR_CHECK_EQ(flow.maximise(targets.per_type, remaining),
              std::accumulate(remaining.begin(), remaining.end(), std::size_t{0}),
              "the parts' targets can be met together");

  // Step 4: most constrained types first, each drawing uniformly among the unassigned
  // buildings it admits; a class whose use would strand a later type is skipped.
  std::vector<std::size_t> admitted_count(types.size(), 0);
  for (std::size_t g = 0; g < types.size(); ++g) {
    for (std::size_t k = 0; k < class_count; ++k) {
      if (admits[g][k]) admitted_count[g] += classes.members[k].size();
    }
  }
  std::vector<std::size_t> draw_order(types.size());
  std::iota(draw_order.begin(), draw_order.end(), std::size_t{0});
  std::stable_sort(draw_order.begin(), draw_order.end(), [&](std::size_t a, std::size_t b) {
    return admitted_count[a] < admitted_count[b];
  });
  std::vector<std::vector<std::size_t>> unassigned = classes.members;
  for (const std::size_t g : draw_order) {
    std::vector<bool> skipped(class_count, false);
    for (std::size_t drawn = 0; drawn < targets.per_type[g];) {
      std::size_t candidates = 0;
      for (std::size_t k = 0; k < class_count; ++k) {
        if (admits[g][k] && !skipped[k]) candidates += unassigned[k].size();
      }
      UR_CHECK_GT(candidates, 0, "a type with a met target has buildings to draw from");
      std::uint64_t pick = random.below(candidates);
      std::size_t k = 0;
      while (!admits[g][k] || skipped[k] || pick >= unassigned[k].size()) {
        if (admits[g][k] && !skipped[k]) pick -= unassigned[k].size();
        ++k;
      }
      if (!flow.take(g, k)) {
        skipped[k] = true;  // stays impossible for g while it draws (its choices only narrow)
        continue;
      }
      std::vector<std::size_t>& members = unassigned[k];
      const std::size_t building = members[pick];
      members[pick] = members.back();
      members.pop_back();
      result.type_of_building[building] = types[g].type;
      ++result.random_count[g];
      ++drawn;
    }
  }
  return result;
}

}  // namespace urbanray::scene

// The pseudo-urban city assignment (scene/city_assignment.h): Hamilton target counts, rules,
// shortfall hand-over, reproducibility, explicit types.
#include "scene/city_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/split_mix64.h"
#include "scene/type_share_flow.h"

namespace urbanray::scene {
namespace {

std::vector<CityBuilding> buildings_of_height(std::size_t count, double height_m) {
  return std::vector<CityBuilding>(count, CityBuilding{height_m, 100.0, std::nullopt});
}

// The thesis' example: eight types at 12.5 % each; type numbers 10, 11, ... so that they
// are not mistaken for positions.
std::vector<CityTypeShare> eight_even_types() {
  std::vector<CityTypeShare> types;
  for (std::size_t g = 0; g < 8; ++g) types.push_back({10 + g, 12.5, {}});
  return types;
}

// How many buildings got each type number.
std::vector<std::size_t> tally(const CityAssignment& assignment, std::size_t type_numbers) {
  std::vector<std::size_t> counts(type_numbers, 0);
  for (const auto& type : assignment.type_of_building) {
    if (type) ++counts.at(*type);
  }
  return counts;
}

TEST(LargestRemainder, GivesTheLeftOverSeatsToTheLargestFractions) {
  const std::vector<std::size_t> order{0, 1, 2};
  // 50:30:20 of 7 seats: quotas 3.5, 2.1, 1.4; whole parts 3 + 2 + 1 = 6, one seat left for
  // the largest fraction (0.5).
  const std::vector<double> weights{50, 30, 20};
  EXPECT_EQ(largest_remainder(7, weights, order), (std::vector<std::size_t>{4, 2, 1}));
  // 10 seats: exact quotas 5, 3, 2.
  EXPECT_EQ(largest_remainder(10, weights, order), (std::vector<std::size_t>{5, 3, 2}));
  EXPECT_EQ(largest_remainder(0, weights, order), (std::vector<std::size_t>{0, 0, 0}));
}

TEST(LargestRemainder, BreaksExactTiesInTheGivenOrder) {
  const std::vector<double> equal{1, 1, 1};
  EXPECT_EQ(largest_remainder(4, equal, std::vector<std::size_t>{0, 1, 2}),
            (std::vector<std::size_t>{2, 1, 1}));
  EXPECT_EQ(largest_remainder(4, equal, std::vector<std::size_t>{2, 0, 1}),
            (std::vector<std::size_t>{1, 1, 2}));
  EXPECT_EQ(largest_remainder(5, equal, std::vector<std::size_t>{2, 0, 1}),
            (std::vector<std::size_t>{2, 1, 2}));
  // 100/3 % each: the quotas are 1/3 of 4 up to rounding, still ties.
  const std::vector<double> thirds{100.0 / 3, 100.0 / 3, 100.0 / 3};
  EXPECT_EQ(largest_remainder(4, thirds, std::vector<std::size_t>{1, 2, 0}),
            (std::vector<std::size_t>{1, 2, 1}));
}

TEST(LargestRemainder, AlwaysSumsToTheSeatsAndStaysWithinOneOfTheQuota) {
  SplitMix64 random(2024);
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t parties = 1 + random.below(12);
    const std::size_t seats = random.below(5000);
    std::vector<double> weights;
    for (std::size_t i = 0; i < parties; ++i)
      weights.push_back(0.01 + 0.001 * static_cast<double>(random.below(100000)));
    std::vector<std::size_t> order(parties);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::vector<std::size_t> result = largest_remainder(seats, weights, order);
    EXPECT_EQ(std::accumulate(result.begin(), result.end(), std::size_t{0}), seats);
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    for (std::size_t i = 0; i < parties; ++i) {
      const double quota = static_cast<double>(seats) * weights[i] / total;
      EXPECT_LE(std::abs(static_cast<double>(result[i]) - quota), 1.0);
    }
  }
}

TEST(CityAssignment, EightEvenTypesGetExactCounts) {
  const std::vector<CityTypeShare> types = eight_even_types();
  // 8, 16 and 1000 buildings divide evenly: exactly 1, 2 and 125 each.
  for (const std::size_t n : {std::size_t{8}, std::size_t{16}, std::size_t{1000}}) {
    const CityAssignment city = assign_city(buildings_of_height(n, 10), types, 7);
    const std::vector<std::size_t> counts = tally(city, 18);
    for (std::size_t g = 0; g < 8; ++g) {
      EXPECT_EQ(counts[10 + g], n / 8) << n << " buildings, genre " << g;
      EXPECT_EQ(city.random_count[g], n / 8);
    }
    EXPECT_EQ(city.explicit_count, 0u);
    EXPECT_EQ(city.eligible_for_none, 0u);
    EXPECT_TRUE(std::all_of(city.type_of_building.begin(), city.type_of_building.end(),
                            [](const auto& type) { return type.has_value(); }));
  }
}

TEST(CityAssignment, SeventeenBuildingsGiveOneTypeAThird) {
  // Quotas 2.125 each: whole parts 16, the 17th building to one type (a tie, drawn at
  // random): seven types with 2 and one with 3, whichever the seed.
  for (const std::uint64_t seed : {1ull, 2ull, 3ull, 99ull}) {
    const CityAssignment city = assign_city(buildings_of_height(17, 10), eight_even_types(), seed);
    std::vector<std::size_t> counts = city.random_count;
    EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), std::size_t{0}), 17u);
    std::sort(counts.begin(), counts.end());
    EXPECT_EQ(counts, (std::vector<std::size_t>{2, 2, 2, 2, 2, 2, 2, 3}));
  }
}

TEST(CityAssignment, TheExtraBuildingOfATieGoesToDifferentTypesWithDifferentSeeds) {
  std::vector<bool> got_the_third(8, false);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const CityAssignment city = assign_city(buildings_of_height(17, 10), eight_even_types(), seed);
    for (std::size_t g = 0; g < 8; ++g)
      got_the_third[g] = got_the_third[g] || city.random_count[g] == 3;
  }
  // Each type wins a draw with probability 1/8: missing in all 200 has chance (7/8)^200.
  EXPECT_EQ(std::count(got_the_third.begin(), got_the_third.end(), true), 8);
}

TEST(CityAssignment, SkyscrapersGoOnlyToTallBuildings) {
  // 5 buildings of 50 m among 20; the skyscraper type (25 %) is limited to 40 m and up.
  std::vector<CityBuilding> buildings = buildings_of_height(20, 10);
  for (const std::size_t tall : {2, 5, 11, 12, 19}) buildings[tall].height_m = 50;
  TypeRules tall_only;
  tall_only.min_height_m = 40;
  const std::vector<CityTypeShare> types{{0, 25, tall_only}, {1, 75, {}}};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CityAssignment city = assign_city(buildings, types, seed);
    EXPECT_EQ(city.random_count, (std::vector<std::size_t>{5, 15}));
    for (std::size_t b = 0; b < buildings.size(); ++b) {
      EXPECT_EQ(*city.type_of_building[b] == 0, buildings[b].height_m == 50) << b;
    }
  }
}

TEST(CityAssignment, RuleBoundsAreHalfOpen) {
  TypeRules rules;
  rules.min_height_m = 40;
  rules.max_height_m = 100;
  rules.min_footprint_m2 = 50;
  rules.max_footprint_m2 = 500;
  EXPECT_TRUE(rules.admits(40, 50));
  EXPECT_FALSE(rules.admits(39.999, 50));
  EXPECT_FALSE(rules.admits(100, 50));
  EXPECT_TRUE(rules.admits(99.9, 499.9));
  EXPECT_FALSE(rules.admits(60, 500));
  EXPECT_FALSE(rules.admits(60, 49));
  EXPECT_TRUE(TypeRules{}.admits(0, 0));
}

TEST(CityAssignment, AShortTypePassesItsShortfallOnInProportion) {
  // The skyscraper type wants 50 % of 20 = 10 but only 5 buildings are tall enough: it gets
  // those 5, and its shortfall of 5 goes to the others in proportion 30 : 20, i.e. the other
  // 15 buildings split 9 : 6.
  std::vector<CityBuilding> buildings = buildings_of_height(20, 10);
  for (std::size_t b = 0; b < 5; ++b) buildings[3 * b].height_m = 60;
  TypeRules tall_only;
  tall_only.min_height_m = 40;
  const std::vector<CityTypeShare> types{{0, 50, tall_only}, {1, 30, {}}, {2, 20, {}}};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CityAssignment city = assign_city(buildings, types, seed);
    EXPECT_EQ(city.random_count, (std::vector<std::size_t>{5, 9, 6}));
  }
}

TEST(CityAssignment, TypesSharingTooFewBuildingsShareThemInProportion) {
  // A and B (40 % each) admit only the 4 buildings over 40 m of 10; C (20 %) admits all.
  // Targets 4, 4, 2 cannot be met: A and B get the 4 tall ones, 2 : 2, and C the other 6.
  std::vector<CityBuilding> buildings = buildings_of_height(10, 10);
  for (const std::size_t tall : {0, 1, 2, 3}) buildings[tall].height_m = 45;
  TypeRules tall_only;
  tall_only.min_height_m = 40;
  const std::vector<CityTypeShare> types{{0, 40, tall_only}, {1, 40, tall_only}, {2, 20, {}}};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CityAssignment city = assign_city(buildings, types, seed);
    EXPECT_EQ(city.random_count, (std::vector<std::size_t>{2, 2, 6}));
    for (std::size_t b = 4; b < 10; ++b) EXPECT_EQ(city.type_of_building[b], 2u);
  }
}

TEST(CityAssignment, ATypeNoBuildingMeetsGetsNone) {
  TypeRules very_tall;
  very_tall.min_height_m = 300;
  const std::vector<CityTypeShare> types{{0, 20, very_tall}, {1, 40, {}}, {2, 40, {}}};
  const CityAssignment city = assign_city(buildings_of_height(10, 10), types, 5);
  EXPECT_EQ(city.random_count, (std::vector<std::size_t>{0, 5, 5}));
}

TEST(CityAssignment, BuildingsNoTypeAdmitsKeepNoType) {
  TypeRules low, high;
  low.max_height_m = 20;
  high.min_height_m = 40;
  const std::vector<CityTypeShare> types{{0, 50, low}, {1, 50, high}};
  std::vector<CityBuilding> buildings = buildings_of_height(6, 30);  // in neither
  buildings[0].height_m = 10;
  buildings[1].height_m = 50;
  const CityAssignment city = assign_city(buildings, types, 5);
  EXPECT_EQ(city.eligible_for_none, 4u);
  EXPECT_EQ(city.type_of_building[0], 0u);
  EXPECT_EQ(city.type_of_building[1], 1u);
  for (std::size_t b = 2; b < 6; ++b) EXPECT_FALSE(city.type_of_building[b].has_value());
  EXPECT_EQ(city.random_count, (std::vector<std::size_t>{1, 1}));
}

TEST(CityAssignment, CrossingRulesNeverStrandALaterType) {
  // Classes: X tall and small, Y tall and big, Z short and big (2 buildings each). A admits
  // tall (X, Y), B big (Y, Z), C short (Z): targets 2 each. C draws first and takes Z; if A
  // then took a Y, B could not reach 2. The only assignment is A = X, B = Y, C = Z.
  std::vector<CityBuilding> buildings{{50, 100, {}}, {50, 100, {}}, {50, 900, {}},
                                      {50, 900, {}}, {10, 900, {}}, {10, 900, {}}};
  TypeRules tall, big, short_;
  tall.min_height_m = 40;
  big.min_footprint_m2 = 500;
  short_.max_height_m = 40;
  const std::vector<CityTypeShare> types{
      {0, 100.0 / 3, tall}, {1, 100.0 / 3, big}, {2, 100.0 / 3, short_}};
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const CityAssignment city = assign_city(buildings, types, seed);
    EXPECT_EQ(city.type_of_building, (std::vector<std::optional<std::size_t>>{0, 0, 1, 1, 2, 2}))
        << "seed " << seed;
  }
}

TEST(CityAssignment, RandomRulesAlwaysGiveEveryEligibleBuildingAnAdmittingType) {
  SplitMix64 random(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<CityBuilding> buildings;
    const std::size_t count = random.below(60);
    for (std::size_t b = 0; b < count; ++b) {
      buildings.push_back({static_cast<double>(random.below(100)),
                           static_cast<double>(random.below(1000)), std::nullopt});
    }
    std::vector<CityTypeShare> types;
    const std::size_t type_count = 1 + random.below(6);
    for (std::size_t g = 0; g < type_count; ++g) {
      CityTypeShare type{g, 100.0 / static_cast<double>(type_count), {}};
      if (random.below(2)) type.rules.min_height_m = static_cast<double>(random.below(60));
      if (random.below(3) == 0)
        type.rules.max_footprint_m2 = static_cast<double>(random.below(1000));
      if (random.below(3) == 0)
        type.rules.min_footprint_m2 = static_cast<double>(random.below(500));
      types.push_back(type);
    }
    const CityAssignment city = assign_city(buildings, types, random.next());
    std::size_t eligible = 0;
    for (std::size_t b = 0; b < buildings.size(); ++b) {
      const bool admitted = std::any_of(types.begin(), types.end(), [&](const CityTypeShare& g) {
        return g.rules.admits(buildings[b].height_m, buildings[b].footprint_area_m2);
      });
      eligible += admitted;
      ASSERT_EQ(city.type_of_building[b].has_value(), admitted) << "trial " << trial;
      if (admitted) {
        const CityTypeShare& type = types[*city.type_of_building[b]];
        EXPECT_TRUE(type.rules.admits(buildings[b].height_m, buildings[b].footprint_area_m2));
      }
    }
    EXPECT_EQ(city.eligible_for_none, buildings.size() - eligible);
    EXPECT_EQ(std::accumulate(city.random_count.begin(), city.random_count.end(), std::size_t{0}),
              eligible);
  }
}

TEST(CityAssignment, TheSameSeedGivesTheSameCityAndOtherSeedsOtherCities) {
  const std::vector<CityBuilding> buildings = buildings_of_height(1000, 10);
  const CityAssignment first = assign_city(buildings, eight_even_types(), 7);
  EXPECT_EQ(assign_city(buildings, eight_even_types(), 7).type_of_building, first.type_of_building);
  for (const std::uint64_t seed : {8ull, 0ull, 0xFFFFFFFFFFFFFFFFull}) {
    const CityAssignment other = assign_city(buildings, eight_even_types(), seed);
    EXPECT_EQ(other.random_count, first.random_count);  // the counts are exact either way
    std::size_t differing = 0;
    for (std::size_t b = 0; b < buildings.size(); ++b) {
      differing += other.type_of_building[b] != first.type_of_building[b];
    }
    // Two independent draws agree on a building with probability 1/8: expect 875 differ.
    EXPECT_GT(differing, 800u) << "seed " << seed;
  }
}

TEST(CityAssignment, ExplicitTypesWin) {
  // Buildings 0 and 5 were given type 42 by name (not among the random types) and type 1;
  // the other 8 split 50 : 50.
  std::vector<CityBuilding> buildings = buildings_of_height(10, 10);
  buildings[0].explicit_type = 42;
  buildings[5].explicit_type = 1;
  TypeRules never;
  never.min_height_m = 1000;
  buildings[5].height_m = 5;
  const std::vector<CityTypeShare> types{{1, 50, {}}, {2, 50, {}}};
  const CityAssignment city = assign_city(buildings, types, 3);
  EXPECT_EQ(city.type_of_building[0], 42u);
  EXPECT_EQ(city.type_of_building[5], 1u);
  EXPECT_EQ(city.explicit_count, 2u);
  EXPECT_EQ(city.random_count, (std::vector<std::size_t>{4, 4}));
  // An explicit type is kept even where the type's own rules would not admit the building.
  const std::vector<CityTypeShare> ruled{{1, 50, never}, {2, 50, {}}};
  const CityAssignment ruled_city = assign_city(buildings, ruled, 3);
  EXPECT_EQ(ruled_city.type_of_building[5], 1u);
  EXPECT_EQ(ruled_city.random_count, (std::vector<std::size_t>{0, 8}));
}

TEST(CityAssignment, NoTypesOrNoBuildings) {
  const CityAssignment no_types = assign_city(buildings_of_height(3, 10), {}, 1);
  EXPECT_EQ(no_types.eligible_for_none, 3u);
  EXPECT_EQ(no_types.type_of_building.size(), 3u);
  const CityAssignment no_buildings = assign_city({}, eight_even_types(), 1);
  EXPECT_TRUE(no_buildings.type_of_building.empty());
  EXPECT_EQ(no_buildings.random_count, std::vector<std::size_t>(8, 0));
}

TEST(TypeShareFlow, FindsTheBlockingTypesAndReroutesTakes) {
  // Genres 0 and 1 admit class 0 (1 building); type 2 admits classes 0 and 1 (3 buildings).
  TypeShareFlow flow({{true, false}, {true, false}, {true, true}});
  const std::vector<std::size_t> sizes{1, 3};
  EXPECT_EQ(flow.maximise(std::vector<std::size_t>{1, 1, 2}, sizes), 3u);
  EXPECT_EQ(flow.blocking_types(), (std::vector<bool>{true, true, false}));
  // Feasible targets 1, 0, 3 fill both classes; type 2 taking a building of class 0 would
  // leave type 0 nothing.
  ASSERT_EQ(flow.maximise(std::vector<std::size_t>{1, 0, 3}, sizes), 4u);
  EXPECT_FALSE(flow.take(2, 0));
  EXPECT_TRUE(flow.take(2, 1));
  EXPECT_TRUE(flow.take(0, 0));
  EXPECT_EQ(flow.flow(2, 1), 2u);
  // Genre 0 admits both classes, type 1 only class 1 (one building each): type 0 taking
  // class 1 would strand type 1, and nobody can move.
  TypeShareFlow reroute({{true, true}, {false, true}});
  ASSERT_EQ(reroute.maximise(std::vector<std::size_t>{1, 1}, std::vector<std::size_t>{1, 1}), 2u);
  EXPECT_FALSE(reroute.take(0, 1));
  // Both types admit both classes: type 0 taking the class type 1 holds moves type 1 over.
  TypeShareFlow swap({{true, true}, {true, true}});
  ASSERT_EQ(swap.maximise(std::vector<std::size_t>{1, 1}, std::vector<std::size_t>{1, 1}), 2u);
  const std::size_t class_of_genre_0 = swap.flow(0, 0) == 1 ? 0 : 1;
  EXPECT_TRUE(swap.take(0, 1 - class_of_genre_0));  // type 1 moves over
  EXPECT_EQ(swap.flow(1, class_of_genre_0), 1u);
}

TEST(CityAssignment, RulesOnAttributesAdmitOnlyBuildingsThatHaveThem) {
  TypeRules rules;
  rules.function = "residential";
  rules.min_year_of_construction = 1900;
  rules.max_year_of_construction = 1950;
  CityBuilding old_house{10, 100, std::nullopt, "residential", "gabled", 1931.0, 2.0};
  EXPECT_TRUE(rules.admits(old_house));
  CityBuilding new_house = old_house;
  new_house.year_of_construction = 1950;  // max is exclusive
  EXPECT_FALSE(rules.admits(new_house));
  CityBuilding office = old_house;
  office.function = "office";
  EXPECT_FALSE(rules.admits(office));
  CityBuilding unknown_year = old_house;
  unknown_year.year_of_construction.reset();
  EXPECT_FALSE(rules.admits(unknown_year));
  // Without attribute rules, attributes do not matter.
  EXPECT_TRUE(TypeRules{}.admits(unknown_year));
}

}  // namespace
}  // namespace urbanray::scene

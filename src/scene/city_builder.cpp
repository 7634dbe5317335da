#include "scene/city_builder.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <random>

#include "core/check.h"
#include "core/input_error.h"
#include "materials/building_type_registry.h"
#include "scene/city_assignment.h"
#include "scene/footprint.h"

namespace urbanray::scene {
namespace {

constexpr double kPercentSumTolerance = 1e-6;

// A type given to one building by name, and where.
struct ExplicitType {
  materials::BuildingTypeId type;
  FileLocation where;
  std::string label;
};

std::optional<double> bound(const std::optional<Located<double>>& value, const char* attribute,
                            const char* unit) {
  if (!value) return std::nullopt;
  if (value->value < 0) {
    throw InputError(value->where, value->label + ": " + attribute +
                                       " must be zero or a positive number of " + unit);
  }
  return value->value;
}

void require_below(const std::optional<Located<double>>& low, const char* low_name,
                   const std::optional<Located<double>>& high, const char* high_name) {
  if (low && high && !(high->value > low->value)) {
    throw InputError(high->where, high->label + ": " + high_name + " must be greater than " +
                                      low_name + " (" + low->text + ")");
  }
}

TypeRules rules_of(const CityTypeShareDescription& type) {
  TypeRules rules;
  rules.min_height_m = bound(type.min_height_m, "min_height_m", "metres");
  rules.max_height_m = bound(type.max_height_m, "max_height_m", "metres");
  rules.min_footprint_m2 = bound(type.min_footprint_m2, "min_footprint_m2", "square metres");
  rules.max_footprint_m2 = bound(type.max_footprint_m2, "max_footprint_m2", "square metres");
  require_below(type.min_height_m, "min_height_m", type.max_height_m, "max_height_m");
  require_below(type.min_footprint_m2, "min_footprint_m2", type.max_footprint_m2,
                "max_footprint_m2");
  if (type.function) rules.function = type.function->value;
  if (type.roof_type) rules.roof_type = type.roof_type->value;
  if (type.min_year) rules.min_year_of_construction = type.min_year->value;
  if (type.max_year) rules.max_year_of_construction = type.max_year->value;
  rules.min_storeys_above_ground = bound(type.min_storeys, "min_storeys", "storeys");
  rules.max_storeys_above_ground = bound(type.max_storeys, "max_storeys", "storeys");
  require_below(type.min_year, "min_year", type.max_year, "max_year");
  require_below(type.min_storeys, "min_storeys", type.max_storeys, "max_storeys");
  return rules;
}

// The sum to 10 significant digits: 50 + 50.01 reads "100.01", not the binary sum's
// "100.00999999999999"; the tolerance (1e-6 of 100) is well above that precision.
std::string readable_sum(double sum) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", sum);
  return text;
}

// <cityConfiguration>'s building types and their shares, checked: known types, each once, perc
// in (0, 100] summing to 100, sound rules.
std::vector<CityTypeShare> city_types(const CityConfigurationDescription& city,
                                      const materials::BuildingTypeRegistry& registry) {
  if (city.types.empty()) {
    throw InputError(city.where,
                     "<cityConfiguration>: expected at least one <building_genre> child");
  }
  std::vector<CityTypeShare> shares;
  std::map<std::uint16_t, FileLocation> first_listed;
  double percent_sum = 0;
  for (const CityTypeShareDescription& description : city.types) {
    const materials::BuildingTypeId type =
        registry.require(description.type.value, description.type.where, description.type.label);
    if (const auto [it, inserted] = first_listed.emplace(type.index, description.where);
        !inserted) {
      throw InputError(description.type.where,
                       description.type.label +
                           ": duplicate building type in <cityConfiguration> (first at " +
                           it->second.to_string() + "); list each building type once");
    }
    const Located<double>& perc = description.perc;
    if (!(perc.value > 0 && perc.value <= 100)) {
      throw InputError(perc.where, perc.label + ": perc must be within (0, 100] percent");
    }
    percent_sum += perc.value;
    shares.push_back({type.index, perc.value, rules_of(description)});
  }
  if (std::abs(percent_sum - 100) > kPercentSumTolerance) {
    throw InputError(city.where, "<cityConfiguration>: the percentages sum to " +
                                     readable_sum(percent_sum) +
                                     "; they must sum to 100 (within 1e-6; they are not "
                                     "normalised)");
  }
  return shares;
}

std::uint64_t fresh_seed() {
  std::random_device device;
  const std::uint64_t high = device();
  return (high << 32) ^ device();
}

}  // namespace

bool uses_building_types(const SceneDescription& description) {
  if (description.building_list || description.city_configuration) return true;
  if (!description.buildings) return false;
  for (const BuildingDescription& building : description.buildings->buildings) {
    if (building.type) return true;
  }
  return false;
}

void assign_building_types(const SceneDescription& description,
                           const materials::BuildingTypeRegistry& registry, Scene& scene,
                           std::vector<std::string>* warnings) {
  const std::size_t described = description.buildings ? description.buildings->buildings.size() : 0;
  UR_CHECK_LE(described, scene.buildings.size(), "the scene's buildings come from its description");
  std::vector<std::optional<ExplicitType>> explicit_types(scene.buildings.size());
  scene.building_types = &registry;

  // Step 1: genre= on <building>.
  for (std::size_t i = 0; i < described; ++i) {
    if (const auto& type = description.buildings->buildings[i].type) {
      explicit_types[i] = ExplicitType{registry.require(type->value, type->where, type->label),
                                       type->where, type->label};
    }
  }

  // Step 2: <buildingList>, by id; it may repeat a genre= but not contradict it.
  if (const auto& list = description.building_list) {
    std::map<std::int64_t, std::size_t> index_of_id;
    for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
      index_of_id.emplace(scene.buildings[i].id, i);
    }
    std::map<std::int64_t, FileLocation> listed;
    for (const BuildingListEntryDescription& entry : list->buildings) {
      const std::string id_text = std::to_string(entry.id.value);
      const auto found = index_of_id.find(entry.id.value);
      if (found == index_of_id.end()) {
        throw InputError(entry.id.where,
                         entry.id.label + ": no building of the scene has id " + id_text);
      }
      if (const auto [it, inserted] = listed.emplace(entry.id.value, entry.where); !inserted) {
        throw InputError(entry.id.where, entry.id.label + ": building " + id_text +
                                             " is listed twice in <buildingList> (first at " +
                                             it->second.to_string() + ")");
      }
      const materials::BuildingTypeId type =
          registry.require(entry.type.value, entry.type.where, entry.type.label);
      std::optional<ExplicitType>& chosen = explicit_types[found->second];
      if (chosen && !(chosen->type == type)) {
        throw InputError(entry.type.where, entry.type.label + ": building " + id_text +
                                               " already has building type " +
                                               registry.type(chosen->type).name + " from " +
                                               chosen->label + " at " + chosen->where.to_string() +
                                               "; give each building one type");
      }
      chosen = ExplicitType{type, entry.type.where, entry.type.label};
    }
  }

  // Step 3: <cityConfiguration>: the other buildings at random (city_assignment.h).
  std::vector<CityBuilding> city_buildings;
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    const Building& building = scene.buildings[i];
    std::optional<std::size_t> explicit_type;
    if (explicit_types[i]) explicit_type = explicit_types[i]->type.index;
    CityBuilding facts;
    facts.height_m = building.height_m;
    facts.footprint_area_m2 = std::abs(signed_area(building.footprint_m));
    facts.function = building.attributes.function;
    facts.roof_type = building.attributes.roof_type;
    if (building.attributes.year_of_construction)
      facts.year_of_construction = *building.attributes.year_of_construction;
    if (building.attributes.storeys_above_ground)
      facts.storeys_above_ground = *building.attributes.storeys_above_ground;
    facts.explicit_type = explicit_type;
    city_buildings.push_back(std::move(facts));
  }
  std::vector<std::optional<std::size_t>> type_of_building(scene.buildings.size());
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    type_of_building[i] = city_buildings[i].explicit_type;
  }
  if (const auto& city = description.city_configuration) {
    const std::vector<CityTypeShare> shares = city_types(*city, registry);
    CityAssignmentReport report;
    if (city->seed) {
      report.seed = city->seed->value;
      report.seed_source = CitySeedSource::city_configuration;
    } else if (description.settings && description.settings->seed) {
      report.seed = description.settings->seed->value;
      report.seed_source = CitySeedSource::settings;
    } else {
      report.seed = fresh_seed();
      report.seed_source = CitySeedSource::random_device;
    }
    const CityAssignment assignment = assign_city(city_buildings, shares, report.seed);
    type_of_building = assignment.type_of_building;
    for (std::size_t g = 0; g < shares.size(); ++g) {
      report.types.push_back({materials::BuildingTypeId{static_cast<std::uint16_t>(shares[g].type)},
                              shares[g].percent, assignment.random_count[g]});
    }
    report.explicitly_typed = assignment.explicit_count;
    report.without_eligible_type = assignment.eligible_for_none;
    if (report.without_eligible_type > 0 && warnings) {
      warnings->push_back(city->where.to_string() + ": <cityConfiguration>: " +
                          std::to_string(report.without_eligible_type) + " of " +
                          std::to_string(scene.buildings.size() - report.explicitly_typed) +
                          " buildings meet the rules of no <building_genre> and keep no "
                          "building type");
    }
    scene.city = std::move(report);
  }

  // Step 4: the types, and their materials where the file named none.
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    if (!type_of_building[i]) continue;
    Building& building = scene.buildings[i];
    building.building_type =
        materials::BuildingTypeId{static_cast<std::uint16_t>(*type_of_building[i])};
    const materials::BuildingType& type = registry.type(*building.building_type);
    const BuildingDescription* written =
        i < described ? &description.buildings->buildings[i] : nullptr;
    if (!written || !written->material) building.wall_material = type.base_material;
    if (!written || !written->roof_material) building.roof_material = type.roof_material;
  }
}

}  // namespace urbanray::scene

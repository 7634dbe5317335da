#include "scene/material_lookup.h"

#include "core/input_error.h"

namespace urbanray::scene {

materials::MaterialId lookup_material(const std::optional<Located<std::string>>& name,
                                      materials::MaterialId fallback) {
  if (!name) return fallback;
  const materials::MaterialCatalog& catalog = materials::MaterialCatalog::builtin();
  if (const auto id = catalog.find(name->value)) return *id;
  throw InputError(name->where, name->label + ": unknown material '" + name->value +
                                    "'; valid: " + catalog.names_joined());
}

}  // namespace urbanray::scene

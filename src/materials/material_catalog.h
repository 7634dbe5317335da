// The materials a scene may name. Until the material database (issue 5) lands this is the
// list of names urbanray knows, each with a stable id; scenes refer to materials by id so no
// module passes material names around as keys.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace urbanray::materials {

// Index into MaterialCatalog::names(); stable for a given urbanray version.
struct MaterialId {
  std::uint16_t index = 0;
  constexpr bool operator==(const MaterialId&) const = default;
};

class MaterialCatalog {
 public:
  // The built-in catalog.
  static const MaterialCatalog& builtin();

  std::optional<MaterialId> find(std::string_view name) const;
  std::string_view name(MaterialId id) const;
  std::span<const std::string_view> names() const;
  // "asphalt, black, ..." for error messages.
  std::string names_joined() const;

  // QES's defaults where a building names none.
  MaterialId default_wall() const;
  MaterialId default_roof() const;
  MaterialId default_ground() const;
  MaterialId default_surface() const;

 private:
  MaterialCatalog() = default;
};

}  // namespace urbanray::materials

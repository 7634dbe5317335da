// The per-element state a simulation's models share: typed fields, one value per element.
// Models reach a field through its typed handle (Field<T>), never by name: the producer
// registers it and hands the handle to whoever reads it. A field a model publishes for users
// (simulation/field_descriptor.h) is registered with its descriptor, and found by it
// (find): the recorder and the outputs take every published field from here. Names and units
// of the others are kept only for messages.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "core/check.h"
#include "simulation/field_descriptor.h"

namespace urbanray::simulation {

template <typename T>
struct Field {
  std::uint32_t index = UINT32_MAX;  // into FieldState's fields; UINT32_MAX: not registered
  bool valid() const { return index != UINT32_MAX; }
};

class FieldState {
 public:
  explicit FieldState(std::size_t element_count) : element_count_(element_count) {}

  std::size_t element_count() const { return element_count_; }

  // A new field of element_count() values, all `initial`. `name` (e.g. "surface_temperature")
  // and `unit` (e.g. "K") label it in outputs; a name may be registered once.
  template <typename T>
  Field<T> add(std::string_view name, std::string_view unit, T initial = T{}) {
    return add_storage<T>(name, unit, nullptr, initial);
  }
  // A published field: named by its descriptor, which must be of scope element; each
  // descriptor is registered once.
  template <typename T>
  Field<T> add(const FieldDescriptor& published, T initial = T{}) {
    UR_CHECK(published.scope == FieldScope::element, "a per-element field");
    return add_storage<T>(published.name, published.unit, &published, initial);
  }

  // The published field of that descriptor (by identity, not by name), if it was registered.
  std::optional<Field<double>> find(const FieldDescriptor& published) const;
  // The descriptors of every published field, in registration order.
  std::vector<const FieldDescriptor*> published() const;

  template <typename T>
  std::span<T> values(Field<T> field) {
    return storage<T>(field).values;
  }
  template <typename T>
  std::span<const T> values(Field<T> field) const {
    return const_cast<FieldState*>(this)->storage<T>(field).values;
  }

  // For outputs: every field holding doubles, with its name and unit, in registration order.
  struct DoubleFieldView {
    std::string_view name;
    std::string_view unit;
    std::span<const double> values;
  };
  std::vector<DoubleFieldView> double_fields() const;

 private:
  struct StorageBase {
    virtual ~StorageBase() = default;
    virtual const std::type_info& type() const = 0;
    std::string name;
    std::string unit;
    const FieldDescriptor* published = nullptr;
  };
  template <typename T>
  struct Storage final : StorageBase {
    const std::type_info& type() const override { return typeid(T); }
    std::vector<T> values;
  };

  template <typename T>
  Field<T> add_storage(std::string_view name, std::string_view unit,
                       const FieldDescriptor* published, T initial) {
    for (const auto& field : fields_) {
      UR_CHECK(field->name != name, "a field name is registered once");
    }
    auto storage = std::make_unique<Storage<T>>();
    storage->name = name;
    storage->unit = unit;
    storage->published = published;
    storage->values.assign(element_count_, initial);
    fields_.push_back(std::move(storage));
    return Field<T>{static_cast<std::uint32_t>(fields_.size() - 1)};
  }

  template <typename T>
  Storage<T>& storage(Field<T> field) {
    UR_CHECK_LT(field.index, fields_.size(), "the field was registered with this state");
    StorageBase& base = *fields_[field.index];
    UR_CHECK_EQ(base.type(), typeid(T), "the field's handle has its type");
    return static_cast<Storage<T>&>(base);
  }

  std::size_t element_count_;
  std::vector<std::unique_ptr<StorageBase>> fields_;
};

}  // namespace urbanray::simulation

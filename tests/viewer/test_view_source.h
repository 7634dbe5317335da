// A view source in code over the render tests' box scene: three steps (a high southern sun, a
// low western one, night); temperature and sky view fields whose glass elements are 10 and
// every other element 0, so with material detail off a windowed patch shows its glass share
// times 10.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "materials/material_catalog.h"
#include "mesh/element.h"
#include "mesh/mesh.h"
#include "test_modes.h"
#include "viewer/view_source.h"

namespace urbanray::viewer::testing {

class BoxViewSource final : public ViewSource {
 public:
  explicit BoxViewSource(const mesh::Mesh& mesh)
      : detailed_(mesh::detailed_elements(mesh)), per_patch_(mesh::one_element_per_patch(mesh)) {
    const auto glass = *materials::MaterialCatalog::builtin().find("glass");
    per_patch_values_.assign(per_patch_.elements.size(), 0.0);
    for (const mesh::Element& element : detailed_.elements) {
      const double value = element.material == glass ? 10.0 : 0.0;
      detailed_values_.push_back(value);
      per_patch_values_[element.patch_id] +=
          element.area_fraction * value;  // the area-weighted mean
    }
  }

  int step_count() const override { return 3; }
  std::string step_label(int step) const override { return "step-" + std::to_string(step); }
  Vec3 sun_direction(int step) const override {
    if (step == 0) return normalize(Vec3{0.0, -1.0, 1.5});  // high in the south
    if (step == 1) return normalize(Vec3{-1.0, 0.0, 0.3});  // low in the west
    return normalize(Vec3{0.0, 1.0, -0.5});                 // below the horizon
  }
  bool has_field(render::RenderMode mode) const override {
    return mode == testing::mode_named("temperature") || mode == testing::mode_named("sky_view");
  }
  bool has_material_detail() const override { return true; }
  FieldView field(render::RenderMode mode, int /*step*/, bool material_detail) const override {
    FieldView view;
    view.element_values = material_detail ? detailed_values_ : per_patch_values_;
    view.elements = material_detail ? &detailed_ : &per_patch_;
    view.label =
        mode == testing::mode_named("temperature") ? "surface temperature" : "sky view factor";
    view.unit = mode == testing::mode_named("temperature") ? "K" : "";
    view.range = {0.0, 10.0};
    return view;
  }

  const std::vector<double>& per_patch_values() const { return per_patch_values_; }

 private:
  mesh::ElementTable detailed_, per_patch_;
  std::vector<double> detailed_values_, per_patch_values_;
};

}  // namespace urbanray::viewer::testing

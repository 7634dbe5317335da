#include "mesh/element.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "core/check.h"
#include "materials/face_layout.h"

namespace urbanray::mesh {

std::uint32_t ElementTable::element_at(std::uint32_t patch_id, Vec2 face_uv) const {
  UR_CHECK_LT(patch_id + 1, first_element_of_patch.size(), "patch id within the element table");
  const std::uint32_t first = first_element_of_patch[patch_id];
  const std::uint32_t count = element_count_of_patch(patch_id);
  UR_CHECK_GE(count, 1, "every patch has an element");
  if (count == 1) return first;
  UR_CHECK_NE(mesh, nullptr, "a table with split patches knows its mesh");
  const materials::MaterialId material =
      mesh->faces[mesh->patches[patch_id].face_id].layout.at(face_uv).material;
  std::uint32_t largest = first;
  for (std::uint32_t e = first; e < first + count; ++e) {
    if (elements[e].material == material) return e;
    if (elements[e].area_fraction > elements[largest].area_fraction) largest = e;
  }
  return largest;
}

namespace {

void append_element(ElementTable& table, const Patch& patch, materials::MaterialId material,
                    double area_fraction, Vec2 inside_uv) {
  Element element;
  element.id = static_cast<std::uint32_t>(table.elements.size());
  element.patch_id = patch.id;
  element.material = material;
  element.area_fraction = area_fraction;
  element.area_m2 = area_fraction * patch.area_m2;
  element.inside_uv_m = inside_uv;
  table.elements.push_back(element);
}

Vec2 cell_centre(const Patch& patch) { return (patch.cell.min_m + patch.cell.max_m) * 0.5; }

// One material's samples on a patch: how many, and their sum (for the centroid); the sample
// nearest that centroid is found in a second pass.
struct MaterialTally {
  materials::MaterialId material;
  int count = 0;
  Vec2 sum{0.0, 0.0};
};

}  // namespace

ElementTable one_element_per_patch(const Mesh& mesh) {
  ElementTable table;
  table.elements.reserve(mesh.patches.size());
  table.first_element_of_patch.reserve(mesh.patches.size() + 1);
  for (const Patch& patch : mesh.patches) {
    table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
    append_element(table, patch, patch.material, 1.0, cell_centre(patch));
  }
  table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
  return table;
}

ElementTable detailed_elements(const Mesh& mesh, int samples_per_side) {
  UR_CHECK_GE(samples_per_side, 1, "at least one layout sample per side");
  const std::size_t patch_count = mesh.patches.size();
  const auto n = static_cast<std::size_t>(samples_per_side);
  const double inv_n = 1.0 / static_cast<double>(samples_per_side);

  // Step 1, in parallel: each patch's elements (patch ids fill `patch_id`; ids are set in
  // step 2). A patch's samples are independent of every other patch's.
  std::vector<std::vector<Element>> of_patch(patch_count);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, patch_count, 64),
      [&](const tbb::blocked_range<std::size_t>& range) {
        std::vector<MaterialTally> tallies;
        std::vector<std::uint16_t> sample_material(n * n);  // tally index of each sample
        for (std::size_t p = range.begin(); p != range.end(); ++p) {
          const Patch& patch = mesh.patches[p];
          std::vector<Element>& out = of_patch[p];
          const materials::FaceLayout& layout = mesh.faces[patch.face_id].layout;
          if (layout.is_uniform()) {
            out.push_back({0, patch.id, patch.material, 1.0, patch.area_m2, cell_centre(patch)});
            continue;
          }
          // Layouts with windows are on walls, whose patches fill their grid cells (walls are
          // rectangles cut on the cell grid), so the cell's centres are all on the patch.
          const Vec2 lo = patch.cell.min_m;
          const Vec2 size = patch.cell.max_m - patch.cell.min_m;
          const auto sample_uv = [&](std::size_t column, std::size_t row) {
            return Vec2{lo.x + (static_cast<double>(column) + 0.5) * inv_n * size.x,
                        lo.y + (static_cast<double>(row) + 0.5) * inv_n * size.y};
          };
          tallies.clear();
          for (std::size_t row = 0; row < n; ++row) {
            for (std::size_t column = 0; column < n; ++column) {
              const Vec2 uv = sample_uv(column, row);
              const materials::MaterialId material = layout.at(uv).material;
              std::size_t t = 0;
              while (t < tallies.size() && !(tallies[t].material == material)) ++t;
              if (t == tallies.size()) tallies.push_back({material, 0, {0.0, 0.0}});
              ++tallies[t].count;
              tallies[t].sum = tallies[t].sum + uv;
              sample_material[row * n + column] = static_cast<std::uint16_t>(t);
            }
          }
          const double total = static_cast<double>(n * n);
          for (std::size_t t = 0; t < tallies.size(); ++t) {
            // The element's own sample nearest its centroid (a ring's centroid may lie outside it).
            const Vec2 centroid = tallies[t].sum * (1.0 / static_cast<double>(tallies[t].count));
            Vec2 inside = centroid;
            double best = -1.0;
            for (std::size_t k = 0; k < n * n; ++k) {
              if (sample_material[k] != t) continue;
              const Vec2 d = sample_uv(k % n, k / n) - centroid;
              const double distance2 = d.x * d.x + d.y * d.y;
              if (best < 0.0 || distance2 < best) {
                best = distance2;
                inside = sample_uv(k % n, k / n);
              }
            }
            const double fraction = static_cast<double>(tallies[t].count) / total;
            out.push_back(
                {0, patch.id, tallies[t].material, fraction, fraction * patch.area_m2, inside});
          }
          std::sort(out.begin(), out.end(), [](const Element& a, const Element& b) {
            return a.material.index < b.material.index;
          });
        }
      });

  // Step 2: concatenate in patch order and number the elements.
  ElementTable table;
  table.mesh = &mesh;
  std::size_t element_count = 0;
  for (const auto& elements : of_patch) element_count += elements.size();
  table.elements.reserve(element_count);
  table.first_element_of_patch.reserve(patch_count + 1);
  for (const auto& elements : of_patch) {
    table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
    for (Element element : elements) {
      element.id = static_cast<std::uint32_t>(table.elements.size());
      table.elements.push_back(element);
    }
  }
  table.first_element_of_patch.push_back(static_cast<std::uint32_t>(table.elements.size()));
  return table;
}

}  // namespace urbanray::mesh

#include "output/viewfactor_tables.h"

#include <cmath>
#include <map>
#include <string_view>

#include "core/number_format.h"
#include "output/patch_table.h"

namespace urbanray::output {

std::string viewfactor_patch_table_csv(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                       const viewfactor::ViewFactors& view_factors) {
  // Reuse the patch table line by line so its columns stay exactly those of `urbanray patches`.
  const std::string base = patch_table_csv(mesh);
  std::string csv;
  csv.reserve(base.size() + mesh.patches.size() * 32);
  std::size_t line_start = 0;
  std::size_t row = 0;  // 0 is the header, then patch row - 1
  while (line_start < base.size()) {
    const std::size_t line_end = base.find('\n', line_start);
    csv.append(base, line_start, line_end - line_start);
    if (row == 0) {
      csv += ",sky_view_factor,sky_view_factor_stderr";
    } else {
      const auto patch = static_cast<std::uint32_t>(row - 1);
      double area = 0.0;
      double svf = 0.0;
      double variance = 0.0;
      for (std::uint32_t e = elements.first_element_of_patch[patch];
           e < elements.first_element_of_patch[patch + 1]; ++e) {
        area += elements.elements[e].area_m2;
      }
      for (std::uint32_t e = elements.first_element_of_patch[patch];
           e < elements.first_element_of_patch[patch + 1]; ++e) {
        const double w = area > 0.0 ? elements.elements[e].area_m2 / area : 0.0;
        svf += w * view_factors.sky.sky_view_factor[e];
        variance += std::pow(w * view_factors.sky.sky_view_stderr[e], 2);
      }
      csv += ',';
      csv += format_number(svf);
      csv += ',';
      csv += format_number(std::sqrt(variance));
    }
    csv += '\n';
    line_start = line_end + 1;
    ++row;
  }
  return csv;
}

std::string viewfactor_pairs_csv(const mesh::Mesh& mesh, const mesh::ElementTable& elements,
                                 const viewfactor::ViewFactors& view_factors) {
  std::string csv = "from_patch,to_patch,F,F_stderr\n";
  const auto& f = view_factors.factors;
  struct Sum {
    double factor = 0.0;
    double variance = 0.0;
  };
  for (std::uint32_t patch = 0; patch < mesh.patches.size(); ++patch) {
    double area = 0.0;
    for (std::uint32_t e = elements.first_element_of_patch[patch];
         e < elements.first_element_of_patch[patch + 1]; ++e) {
      area += elements.elements[e].area_m2;
    }
    std::map<std::uint32_t, Sum> row;  // to_patch -> sum, ordered for the output
    for (std::uint32_t e = elements.first_element_of_patch[patch];
         e < elements.first_element_of_patch[patch + 1]; ++e) {
      const double w = area > 0.0 ? elements.elements[e].area_m2 / area : 0.0;
      for (std::uint32_t k = f.row_start[e]; k < f.row_start[e + 1]; ++k) {
        Sum& sum = row[elements.elements[f.to_element[k]].patch_id];
        sum.factor += w * f.factor[k];
        sum.variance += std::pow(w * f.factor_stderr[k], 2);
      }
    }
    for (const auto& [to_patch, sum] : row) {
      csv += std::to_string(patch);
      csv += ',';
      csv += std::to_string(to_patch);
      csv += ',';
      csv += format_number(sum.factor);
      csv += ',';
      csv += format_number(std::sqrt(sum.variance));
      csv += '\n';
    }
  }
  return csv;
}

}  // namespace urbanray::output

// Importing and meshing city models (scene/cityjson_reader.h, mesh/mesh.h), from the model's
// text to the mesh the ray tracers take: parsing, polygon cleaning and merging, placement in
// the local frame, faces, party-wall cutting, terrain pieces, patches.
//   BM_CityImport_DenHaag     DenHaag_01.city.json.zip (844 buildings, 1,653 parts, LoD2 solids,
//                             standing on its TIN relief of 5,595 triangles; third-party data,
//                             skipped without it), default 1 m patches;
//                             the goal: under 2 s on 2 cores
//   BM_CityImport_Generated/N a generated CityJSON 2.0 model of N gabled LoD2 houses on a
//                             grid (8 polygons each, no party walls), 1 m patches
// Counters: buildings, faces, patches, mesh_bytes (the mesh's arrays and outlines) and
// mesh_bytes_per_face (constant if memory is linear in faces), peak_rss_MB (the process's so
// far: run one benchmark alone to read it for that one).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "core/text_file.h"
#include "mesh/mesh.h"
#include "scene/scene_importer.h"
#include "scene/scene_loader.h"

namespace urbanray::bench {
namespace {

std::size_t mesh_bytes(const mesh::Mesh& mesh) {
  std::size_t bytes = mesh.faces.capacity() * sizeof(mesh::Face) +
                      mesh.patches.capacity() * sizeof(mesh::Patch) +
                      mesh.vertices.capacity() * sizeof(Vec3f) +
                      mesh.primitives.capacity() * sizeof(mesh.primitives[0]) +
                      mesh.primitive_patch.capacity() * sizeof(std::uint32_t);
  for (const mesh::Face& face : mesh.faces) {
    for (const auto& ring : face.outline.included) bytes += ring.capacity() * sizeof(Vec2);
    for (const auto& ring : face.outline.excluded) bytes += ring.capacity() * sizeof(Vec2);
  }
  return bytes;
}

double peak_rss_MB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

void import_and_mesh(benchmark::State& state, const scene::SceneInput& input) {
  std::size_t buildings = 0, faces = 0, patches = 0, bytes = 0;
  for (auto _ : state) {
    std::vector<std::string> warnings;
    const scene::Scene scene = scene::load_scene(input, warnings);
    const mesh::Mesh mesh = mesh::build_mesh(scene);
    buildings = scene.buildings.size();
    faces = mesh.faces.size();
    patches = mesh.patches.size();
    bytes = mesh_bytes(mesh);
    benchmark::DoNotOptimize(mesh.primitives.data());
  }
  state.counters["buildings"] = static_cast<double>(buildings);
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["patches"] = static_cast<double>(patches);
  state.counters["mesh_bytes"] = static_cast<double>(bytes);
  state.counters["mesh_bytes_per_face"] = static_cast<double>(bytes) / static_cast<double>(faces);
  state.counters["peak_rss_MB"] = peak_rss_MB();
}

void BM_CityImport_DenHaag(benchmark::State& state) {
  const char* folder = std::getenv("URBANRAY_DATA_DIR");
  const std::filesystem::path path =
      std::filesystem::path(folder != nullptr && *folder != '\0' ? folder
                                                                 : URBANRAY_DEFAULT_DATA_DIR) /
      "city/DenHaag_01.city.json.zip";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("third-party data not found: " + path.string()).c_str());
    return;
  }
  import_and_mesh(state, scene::read_scene_input(path));
}

// N houses 10 x 8 m, eaves 6 m, ridge 9 m, on a square grid with 6 m streets: vertices in
// millimetres from a translate in the Netherlands' EPSG:7415 coordinates.
std::string generated_city(long houses) {
  const long side = static_cast<long>(std::ceil(std::sqrt(static_cast<double>(houses))));
  std::string objects, vertices;
  long vertex = 0;
  for (long h = 0; h < houses; ++h) {
    const long x0 = (h % side) * 16000, y0 = (h / side) * 14000;
    const long x1 = x0 + 10000, y1 = y0 + 8000, ym = y0 + 4000;
    const long corners[10][3] = {{x0, y0, 0},    {x1, y0, 0},    {x1, y1, 0},    {x0, y1, 0},
                                 {x0, y0, 6000}, {x1, y0, 6000}, {x1, y1, 6000}, {x0, y1, 6000},
                                 {x0, ym, 9000}, {x1, ym, 9000}};
    for (const auto& c : corners) {
      vertices += (vertex == 0 && h == 0 ? "" : ",") + std::string("[") + std::to_string(c[0]) +
                  "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + "]";
      ++vertex;
    }
    auto v = [&](int i) { return std::to_string(vertex - 10 + i); };
    auto ring = [&](std::initializer_list<int> indices) {
      std::string text = "[[";
      for (const int i : indices) text += (text.size() > 2 ? "," : "") + v(i);
      return text + "]]";
    };
    const std::string surfaces = ring({0, 3, 2, 1}) + "," + ring({4, 5, 9, 8}) + "," +
                                 ring({6, 7, 8, 9}) + "," + ring({0, 1, 5, 4}) + "," +
                                 ring({2, 3, 7, 6}) + "," + ring({1, 2, 6, 9, 5}) + "," +
                                 ring({3, 0, 4, 8, 7});
    objects += (h == 0 ? "" : ",") + std::string("\"house-") + std::to_string(h) +
               "\":{\"type\":\"Building\",\"geometry\":[{\"type\":\"Solid\",\"lod\":\"2.2\","
               "\"boundaries\":[[" +
               surfaces +
               "]],\"semantics\":{\"surfaces\":[{\"type\":\"GroundSurface\"},{\"type\":"
               "\"RoofSurface\"},{\"type\":\"WallSurface\"}],\"values\":[[0,1,1,2,2,2,2]]}}]}";
  }
  return "{\"type\":\"CityJSON\",\"version\":\"2.0\",\"transform\":{\"scale\":[0.001,0.001,0.001],"
         "\"translate\":[85000,447000,0]},\"metadata\":{\"referenceSystem\":"
         "\"https://www.opengis.net/def/crs/EPSG/0/7415\"},\"CityObjects\":{" +
         objects + "},\"vertices\":[" + vertices + "]}";
}

void BM_CityImport_Generated(benchmark::State& state) {
  static std::map<long, std::string> texts;
  std::string& text = texts[state.range(0)];
  if (text.empty()) text = generated_city(state.range(0));
  state.counters["model_MB"] = static_cast<double>(text.size()) / (1 << 20);
  import_and_mesh(state, scene::SceneInput{"generated.city.json", text});
}

BENCHMARK(BM_CityImport_DenHaag)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CityImport_Generated)
    ->Arg(1000)
    ->Arg(2500)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace urbanray::bench

BENCHMARK_MAIN();

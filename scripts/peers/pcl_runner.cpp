// pcl_runner: meshbench's driver for two of PCL's surface reconstructions, so `meshbench eval
// --peers` can time and score them beside its own meshers.
//
//   pcl_runner --version
//   pcl_runner greedy-projection    INPUT.ply OUTPUT.ply [options]
//   pcl_runner marching-cubes-hoppe INPUT.ply OUTPUT.ply [options]
//
// INPUT is the file meshbench writes for its peers: binary little-endian PLY, one vertex element
// with double x y z (the point, world frame) and double vx vy vz (the sensor position the point
// was seen from). Normals are PCA normals over the k nearest neighbours
// (pcl::NormalEstimationOMP, setKSearch), each flipped towards its own point's sensor position,
// as meshbench orients its own normals.
//
// Timing: the normals and the reconstruction (and, for marching cubes, welding PCL's triangle
// soup into shared vertices) are timed; reading and writing files are not. The timed steps run
// --repeats times (stopping early once --budget seconds have passed, after at least one run).
// The result is one line on stdout:
//   PEER_RESULT {"library":"PCL 1.13.0","repeats":[[["normals",s],["mesh",s]],...],...}
// and the mesh of the last repeat as binary PLY (float x y z; faces as uchar count + int ids).
//
// Options (both methods): --threads N (normal estimation), --repeats N, --budget SECONDS,
//   --normal-k K (default 20).
// greedy-projection (pcl::GreedyProjectionTriangulation, Marton et al. 2009):
//   --search-radius R  --mu M  --max-nn N  --max-surface-angle DEG  --min-angle DEG
//   --max-angle DEG  --normal-consistency 0|1
// marching-cubes-hoppe (pcl::MarchingCubesHoppe: Hoppe et al. 1992 signed distance to the
// nearest point's tangent plane, contoured by marching cubes):
//   --cell H (grid cell edge; required)  --iso L (default 0)  --dist-ignore D (grid vertices
//   farther than D from every point stay empty; default 2H)  --max-cells N (refuse larger grids,
//   default 3000000)
#include <pcl/common/common.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/pcl_config.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/marching_cubes_hoppe.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Input {
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<std::array<double, 3>> sensors;
};

// Reads the peer input PLY meshbench writes (and nothing else).
Input read_input(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::vector<std::string> properties;
  std::size_t count = 0;
  bool binary_le = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string kind;
      words >> kind;
      binary_le = kind == "binary_little_endian";
    } else if (key == "element") {
      std::string name;
      words >> name >> count;
      if (name != "vertex") throw std::runtime_error(path + ": unexpected element " + name);
    } else if (key == "property") {
      std::string type, name;
      words >> type >> name;
      if (type != "double") throw std::runtime_error(path + ": property " + name + " is not double");
      properties.push_back(name);
    } else if (key == "end_header") {
      break;
    }
  }
  const std::vector<std::string> expected{"x", "y", "z", "vx", "vy", "vz"};
  if (!binary_le || properties != expected)
    throw std::runtime_error(path + ": expected binary_little_endian double x y z vx vy vz");
  Input input;
  input.points->reserve(count);
  input.sensors.reserve(count);
  std::array<double, 6> record{};
  for (std::size_t i = 0; i < count; ++i) {
    if (!in.read(reinterpret_cast<char *>(record.data()), sizeof(record)))
      throw std::runtime_error(path + ": file ends at vertex " + std::to_string(i));
    input.points->push_back(pcl::PointXYZ(static_cast<float>(record[0]), static_cast<float>(record[1]),
                                          static_cast<float>(record[2])));
    input.sensors.push_back({record[3], record[4], record[5]});
  }
  input.points->width = static_cast<std::uint32_t>(input.points->size());
  input.points->height = 1;
  return input;
}

void write_mesh(const std::string &path, const std::vector<float> &xyz, const std::vector<int> &triangles) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\ncomment pcl_runner (meshbench peer)\n"
      << "element vertex " << xyz.size() / 3 << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << triangles.size() / 3 << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.write(reinterpret_cast<const char *>(xyz.data()), static_cast<std::streamsize>(xyz.size() * sizeof(float)));
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const unsigned char three = 3;
    out.write(reinterpret_cast<const char *>(&three), 1);
    out.write(reinterpret_cast<const char *>(&triangles[t]), 3 * sizeof(int));
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

struct Options {
  std::map<std::string, std::string> values;
  double number(const std::string &key, double fallback) const {
    auto it = values.find(key);
    if (it == values.end()) return fallback;
    char *end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v))
      throw std::runtime_error("--" + key + " " + it->second + ": not a number");
    return v;
  }
  bool has(const std::string &key) const { return values.count(key) > 0; }
};

// PCA normals over the k nearest neighbours, each flipped towards its point's sensor; points
// whose neighbourhood gives no normal are left out (PCL returns NaN for them).
pcl::PointCloud<pcl::PointNormal>::Ptr oriented_normals(const Input &input, int k, int threads,
                                                        std::size_t &missing) {
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(input.points);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation(static_cast<unsigned>(threads));
  estimation.setInputCloud(input.points);
  estimation.setSearchMethod(tree);
  estimation.setKSearch(k);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  pcl::PointCloud<pcl::PointNormal>::Ptr with_normals(new pcl::PointCloud<pcl::PointNormal>);
  with_normals->reserve(input.points->size());
  missing = 0;
  for (std::size_t i = 0; i < input.points->size(); ++i) {
    pcl::Normal n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) {
      ++missing;
      continue;
    }
    const auto &p = (*input.points)[i];
    const auto &s = input.sensors[i];
    pcl::flipNormalTowardsViewpoint(p, static_cast<float>(s[0]), static_cast<float>(s[1]),
                                    static_cast<float>(s[2]), n.normal_x, n.normal_y, n.normal_z);
    pcl::PointNormal q;
    q.x = p.x; q.y = p.y; q.z = p.z;
    q.normal_x = n.normal_x; q.normal_y = n.normal_y; q.normal_z = n.normal_z;
    q.curvature = n.curvature;
    with_normals->push_back(q);
  }
  with_normals->width = static_cast<std::uint32_t>(with_normals->size());
  with_normals->height = 1;
  return with_normals;
}

struct Mesh {
  std::vector<float> xyz;
  std::vector<int> triangles;
  std::ostringstream params;
};

// Greedy projection keeps every point with a normal as a vertex (PCL's own output).
void greedy_projection(const pcl::PointCloud<pcl::PointNormal>::Ptr &cloud, const Options &opt, Mesh &mesh) {
  const double deg = M_PI / 180.0;
  const double radius = opt.number("search-radius", 0.1), mu = opt.number("mu", 2.5);
  const int max_nn = static_cast<int>(opt.number("max-nn", 100));
  const double surface = opt.number("max-surface-angle", 45), min_angle = opt.number("min-angle", 10),
               max_angle = opt.number("max-angle", 120);
  const bool consistent = opt.number("normal-consistency", 0) != 0;
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud(cloud);
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp;
  gp.setSearchRadius(radius);
  gp.setMu(mu);
  gp.setMaximumNearestNeighbors(max_nn);
  gp.setMaximumSurfaceAngle(surface * deg);
  gp.setMinimumAngle(min_angle * deg);
  gp.setMaximumAngle(max_angle * deg);
  gp.setNormalConsistency(consistent);
  gp.setInputCloud(cloud);
  gp.setSearchMethod(tree);
  std::vector<pcl::Vertices> polygons;
  gp.reconstruct(polygons);
  mesh.xyz.clear();
  mesh.triangles.clear();
  mesh.xyz.reserve(cloud->size() * 3);
  for (const auto &p : cloud->points) {
    mesh.xyz.push_back(p.x); mesh.xyz.push_back(p.y); mesh.xyz.push_back(p.z);
  }
  for (const auto &poly : polygons)
    for (std::size_t m = 1; m + 1 < poly.vertices.size(); ++m) {
      mesh.triangles.push_back(static_cast<int>(poly.vertices[0]));
      mesh.triangles.push_back(static_cast<int>(poly.vertices[m]));
      mesh.triangles.push_back(static_cast<int>(poly.vertices[m + 1]));
    }
  mesh.params.str("");
  mesh.params << "\"search_radius\":" << radius << ",\"mu\":" << mu << ",\"maximum_nearest_neighbors\":" << max_nn
              << ",\"maximum_surface_angle\":" << surface << ",\"minimum_angle\":" << min_angle
              << ",\"maximum_angle\":" << max_angle << ",\"normal_consistency\":" << (consistent ? "true" : "false");
}

// Marching cubes over PCL's dense grid; the triangle soup is welded into shared vertices.
void marching_cubes_hoppe(const pcl::PointCloud<pcl::PointNormal>::Ptr &cloud, const Options &opt, Mesh &mesh) {
  if (!opt.has("cell")) throw std::runtime_error("marching-cubes-hoppe needs --cell");
  const double h = opt.number("cell", 0), iso = opt.number("iso", 0), ignore = opt.number("dist-ignore", 2 * h);
  const double max_cells = opt.number("max-cells", 3e6);
  if (!(h > 0)) throw std::runtime_error("--cell must be > 0");
  pcl::PointNormal lo, hi;
  pcl::getMinMax3D(*cloud, lo, hi);
  const std::array<double, 3> extent{hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  // PCL's grid spans the bounding box and skips its outermost cell layer: extend the box so the
  // thinnest axis gains at least 2 cells on each side (capped at doubling every axis).
  const double thinnest = std::max(1e-9, std::min({extent[0], extent[1], extent[2]}));
  const double extend = std::min(1.0, 4.0 * h / thinnest);
  std::array<int, 3> res{};
  double cells = 1;
  for (int a = 0; a < 3; ++a) {
    res[a] = std::max(3, static_cast<int>(std::ceil(extent[a] * (1 + extend) / h)) + 1);
    cells *= res[a];
  }
  if (cells > max_cells) {
    std::ostringstream why;
    why << "PCL's dense grid would have " << res[0] << " x " << res[1] << " x " << res[2] << " = " << cells
        << " cells (over --max-cells " << max_cells << "); use a larger voxel size";
    throw std::runtime_error(why.str());
  }
  pcl::search::KdTree<pcl::PointNormal>::Ptr tree(new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud(cloud);
  pcl::MarchingCubesHoppe<pcl::PointNormal> mc;
  mc.setIsoLevel(static_cast<float>(iso));
  mc.setGridResolution(res[0], res[1], res[2]);
  mc.setPercentageExtendGrid(static_cast<float>(extend));
  // PCL compares the distance-ignore threshold with a squared distance.
  if (ignore > 0) mc.setDistanceIgnore(static_cast<float>(ignore * ignore));
  mc.setInputCloud(cloud);
  mc.setSearchMethod(tree);
  pcl::PointCloud<pcl::PointNormal> soup;
  std::vector<pcl::Vertices> polygons;
  mc.reconstruct(soup, polygons);
  // Weld: vertices closer than 1e-5 cells are one.
  const double q = 1e-5 * h;
  std::unordered_map<std::uint64_t, std::vector<std::pair<std::array<long long, 3>, int>>> seen;
  std::vector<int> id(soup.size());
  mesh.xyz.clear();
  mesh.triangles.clear();
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const std::array<long long, 3> key{std::llround(soup[i].x / q), std::llround(soup[i].y / q),
                                       std::llround(soup[i].z / q)};
    const std::uint64_t hash = static_cast<std::uint64_t>(key[0]) * 73856093ULL ^
                               static_cast<std::uint64_t>(key[1]) * 19349663ULL ^
                               static_cast<std::uint64_t>(key[2]) * 83492791ULL;
    auto &bucket = seen[hash];
    int found = -1;
    for (const auto &entry : bucket)
      if (entry.first == key) found = entry.second;
    if (found < 0) {
      found = static_cast<int>(mesh.xyz.size() / 3);
      bucket.emplace_back(key, found);
      mesh.xyz.push_back(soup[i].x); mesh.xyz.push_back(soup[i].y); mesh.xyz.push_back(soup[i].z);
    }
    id[i] = found;
  }
  for (const auto &poly : polygons) {
    const int a = id[poly.vertices[0]], b = id[poly.vertices[1]], c = id[poly.vertices[2]];
    if (a == b || b == c || a == c) continue;  // collapsed by welding
    mesh.triangles.push_back(a); mesh.triangles.push_back(b); mesh.triangles.push_back(c);
  }
  mesh.params.str("");
  mesh.params << "\"cell\":" << h << ",\"grid\":[" << res[0] << "," << res[1] << "," << res[2]
              << "],\"extend_grid\":" << extend << ",\"iso\":" << iso << ",\"dist_ignore\":" << ignore;
}

}  // namespace

int main(int argc, char **argv) {
  const std::string library = std::string("PCL ") + PCL_VERSION_PRETTY;
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::printf("%s\n", library.c_str());
    return 0;
  }
  if (argc < 4) {
    std::fprintf(stderr, "usage: pcl_runner greedy-projection|marching-cubes-hoppe INPUT.ply OUTPUT.ply [--key value ...]\n");
    return 2;
  }
  const std::string method = argv[1], input_path = argv[2], output_path = argv[3];
  try {
    Options opt;
    for (int i = 4; i < argc; i += 2) {
      const std::string key = argv[i];
      if (key.rfind("--", 0) != 0 || i + 1 >= argc) throw std::runtime_error("expected --key value, got " + key);
      opt.values[key.substr(2)] = argv[i + 1];
    }
    if (method != "greedy-projection" && method != "marching-cubes-hoppe")
      throw std::runtime_error("unknown method " + method);
    const int threads = std::max(1, static_cast<int>(opt.number("threads", 1)));
    const int repeats = std::max(1, static_cast<int>(opt.number("repeats", 1)));
    const double budget = opt.number("budget", 1e9);
    const int k = static_cast<int>(opt.number("normal-k", 20));
    const Input input = read_input(input_path);
    if (input.points->empty()) throw std::runtime_error(input_path + " holds no points");
    Mesh mesh;
    std::size_t missing = 0;
    std::ostringstream times;
    times.precision(9);
    const auto started = Clock::now();
    for (int r = 0; r < repeats; ++r) {
      if (r > 0 && seconds_since(started) > budget) break;
      const auto t0 = Clock::now();
      const auto cloud = oriented_normals(input, k, threads, missing);
      const double normals_s = seconds_since(t0);
      const auto t1 = Clock::now();
      if (method == "greedy-projection")
        greedy_projection(cloud, opt, mesh);
      else
        marching_cubes_hoppe(cloud, opt, mesh);
      const double mesh_s = seconds_since(t1);
      times << (r > 0 ? "," : "") << "[[\"normals\"," << normals_s << "],[\"mesh\"," << mesh_s << "]]";
    }
    write_mesh(output_path, mesh.xyz, mesh.triangles);
    std::printf("PEER_RESULT {\"library\":\"%s\",\"points\":%zu,\"points_without_normal\":%zu,"
                "\"vertices\":%zu,\"triangles\":%zu,\"repeats\":[%s],"
                "\"params\":{\"normal_k\":%d,\"threads\":%d,%s}}\n",
                library.c_str(), input.points->size(), missing, mesh.xyz.size() / 3, mesh.triangles.size() / 3,
                times.str().c_str(), k, threads, mesh.params.str().c_str());
    return 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "pcl_runner %s: %s\n", method.c_str(), e.what());
    return 1;
  }
}

// Strict scene parsing: every key known, every type checked, every value inside its rule.
#include "kernels/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

namespace mps {

using nlohmann::json;

SceneError::SceneError(const std::string& f, const std::string& k, const std::string& r)
    : std::runtime_error(f + ": key '" + k + "': " + r), file(f), key(k), rule(r) {}

namespace {

// Edit distance counting a swap of neighbouring letters as one edit ("lenght" -> "length").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Walks one JSON object, remembering which keys were read so unknown ones are rejected.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string path, const std::string& file)
      : j_(j), path_(std::move(path)), file_(file) {
    if (!j_.is_object()) fail(path_.empty() ? "(top level)" : path_, "must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& rule) const {
    throw SceneError(file_, key, rule);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  bool has(const std::string& k) {
    known_.insert(k);
    return j_.contains(k);
  }
  const json& get(const std::string& k) {
    if (!has(k)) fail(key(k), "is required");
    return j_.at(k);
  }

  double number(const std::string& k, const std::function<bool(double)>& ok,
                const std::string& rule) {
    const json& v = get(k);
    if (!v.is_number()) fail(key(k), "must be a number (got " + std::string(v.type_name()) + ")");
    double d = v.get<double>();
    if (!std::isfinite(d) || !ok(d)) fail(key(k), rule + " (got " + fmt(d) + ")");
    // Squares and products of scene numbers must stay finite (c^2, re^2 / l0^2, ...).
    if (std::abs(d) > kLargestNumber || (d != 0 && std::abs(d) < 1 / kLargestNumber))
      fail(key(k),
           "is out of range: magnitudes from 1e-100 to 1e100 are accepted (got " + fmt(d) + ")");
    return d;
  }
  double number_or(const std::string& k, double fallback, const std::function<bool(double)>& ok,
                   const std::string& rule) {
    return has(k) ? number(k, ok, rule) : fallback;
  }
  long integer(const std::string& k, long lo, const std::string& rule) {
    const json& v = get(k);
    if (!v.is_number_integer())
      fail(key(k), "must be an integer (got " + std::string(v.type_name()) + ")");
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(kMaxCount))
      fail(key(k), "is out of range: at most 2^31 - 1 (got " + v.dump() + ")");
    long n = v.get<long>();
    if (n < lo) fail(key(k), rule + " (got " + std::to_string(n) + ")");
    if (n > kMaxCount)
      fail(key(k), "is out of range: at most 2^31 - 1 (got " + std::to_string(n) + ")");
    return n;
  }
  std::string string(const std::string& k) {
    const json& v = get(k);
    if (!v.is_string()) fail(key(k), "must be a string (got " + std::string(v.type_name()) + ")");
    return v.get<std::string>();
  }
  bool boolean_or(const std::string& k, bool fallback) {
    if (!has(k)) return fallback;
    const json& v = j_.at(k);
    if (!v.is_boolean())
      fail(key(k), "must be true or false (got " + std::string(v.type_name()) + ")");
    return v.get<bool>();
  }
  std::array<double, 3> vec3(const std::string& k) {
    const json& v = get(k);
    if (!v.is_array() || v.size() != 3) fail(key(k), "must be an array of 3 numbers [x, y, z]");
    std::array<double, 3> out{};
    for (int a = 0; a < 3; ++a) {
      if (!v[a].is_number() || !std::isfinite(v[a].get<double>()) ||
          std::abs(v[a].get<double>()) > kLargestNumber)
        fail(key(k), "element " + std::to_string(a) + " must be a finite number within 1e100 of 0");
      out[a] = v[a].get<double>();
    }
    return out;
  }
  ObjectReader object(const std::string& k) { return ObjectReader(get(k), key(k), file_); }

  // Every key present must have been asked for.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (known_.count(it.key())) continue;
      std::string best;
      std::size_t best_d = 3;
      for (const auto& k : known_) {
        std::size_t d = edit_distance(it.key(), k);
        if (d < best_d) best_d = d, best = k;
      }
      std::string rule = "unknown key";
      if (!best.empty()) rule += " (did you mean '" + best + "'?)";
      std::string allowed;
      for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
      fail(key(it.key()), rule + "; allowed here: " + allowed);
    }
  }

 private:
  const json& j_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> known_;
};

}  // namespace

std::string scene_name_problem(const std::string& name) {
  if (name.size() > kMaxSceneName)
    return "must be at most " + std::to_string(kMaxSceneName) + " characters (got " +
           std::to_string(name.size()) + ")";
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return std::string(
                 "names output files, so it may hold only letters, digits, '_', '-' and '.' (got "
                 "'") +
             c + "' in \"" + name + "\")";
  if (!std::isalnum(static_cast<unsigned char>(name[0])))
    return "must start with a letter or digit (got \"" + name + "\")";
  return "";
}

namespace {

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };

// n when value == n * unit to within round-off, else -1.
long exact_multiple(double value, double unit) {
  double q = value / unit;
  if (!(q < 1e15)) return -1;  // beyond exact integers in a double (and any count we take)
  double n = std::round(q);
  return std::abs(q - n) <= 1e-6 * std::max(1.0, n) ? static_cast<long>(n) : -1;
}

}  // namespace

long Scene::steps() const {
  return exact_multiple(end_time, dt);
}
long Scene::output_every() const {
  return exact_multiple(output_interval, dt);
}
std::array<int, 3> Scene::cells() const {
  return {static_cast<int>(exact_multiple(tank[0], spacing)),
          static_cast<int>(exact_multiple(tank[1], spacing)),
          static_cast<int>(exact_multiple(tank[2], spacing))};
}

Scene parse_scene(const std::string& text, const std::string& file) {
  json root;
  // nlohmann keeps the last of two equal keys; a scene must not say a thing twice.
  std::vector<std::set<std::string>> open_objects;
  std::vector<std::string> path;
  std::string duplicate;
  auto track = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        open_objects.emplace_back();
        break;
      case json::parse_event_t::object_end:
        open_objects.pop_back();
        break;
      case json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        path.resize(static_cast<std::size_t>(std::max(depth - 1, 0)));
        path.push_back(key);
        if (!open_objects.back().insert(key).second && duplicate.empty()) {
          for (const auto& k : path) duplicate += (duplicate.empty() ? "" : ".") + k;
        }
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    root = json::parse(text, track);
  } catch (const json::parse_error& e) {
    throw SceneError(file, "(syntax)", std::string("not valid JSON: ") + e.what());
  } catch (const json::exception& e) {  // e.g. 1e400: a number a double cannot hold
    std::string key;
    for (const auto& k : path) key += (key.empty() ? "" : ".") + k;
    throw SceneError(file, key.empty() ? "(syntax)" : key,
                     std::string("number out of range: ") + e.what());
  }
  if (!duplicate.empty()) throw SceneError(file, duplicate, "appears twice in the same object");
  ObjectReader r(root, "", file);
  Scene s;
  s.name = r.string("name");
  if (s.name.empty()) r.fail("name", "must not be empty");
  if (const std::string why = scene_name_problem(s.name); !why.empty()) r.fail("name", why);
  s.description = r.has("description") ? r.string("description") : "";

  s.spacing = r.number("spacing", positive, "must be > 0");

  {
    ObjectReader t = r.object("tank");
    const char* names[3] = {"length", "width", "height"};
    for (int a = 0; a < 3; ++a) {
      s.tank[a] = t.number(names[a], positive, "must be > 0");
      if (s.tank[a] / s.spacing > kMaxLatticeCells)
        t.fail(t.key(names[a]), "holds " + fmt(s.tank[a] / s.spacing) + " spacings (" +
                                    fmt(s.spacing) + " m): more than " +
                                    std::to_string(kMaxLatticeCells) + " along one axis");
      if (exact_multiple(s.tank[a], s.spacing) < 1)
        t.fail(t.key(names[a]), "must be a whole number of spacings (" + fmt(s.spacing) +
                                    " m), got " + fmt(s.tank[a] / s.spacing));
    }
    s.closed_top = t.boolean_or("closed_top", false);
    t.finish();
  }

  if (r.has("origin")) {
    s.origin = r.vec3("origin");
    for (double v : s.origin)
      if (!(std::abs(v) <= 1e7)) r.fail("origin", "must be finite and within 1e7 m of 0");
  }

  s.wall_layers = static_cast<int>(r.integer("wall_layers", 1, "must be at least 1"));
  if (s.wall_layers > 10)
    r.fail("wall_layers", "must be at most 10 (got " + std::to_string(s.wall_layers) + ")");
  if (r.has("headroom_layers")) {
    s.headroom_layers = static_cast<int>(r.integer("headroom_layers", 0, "must be >= 0"));
    if (s.headroom_layers > 1000) r.fail("headroom_layers", "must be at most 1000");
  }

  {
    const json& cols = r.get("columns");
    if (!cols.is_array() || cols.empty())
      r.fail("columns", "must be a non-empty array of boxes {\"min\": [x,y,z], \"max\": [x,y,z]}");
    for (std::size_t c = 0; c < cols.size(); ++c) {
      ObjectReader b(cols[c], "columns[" + std::to_string(c) + "]", file);
      Box box{b.vec3("min"), b.vec3("max")};
      b.finish();
      const char* axis = "xyz";
      for (int a = 0; a < 3; ++a) {
        if (!(box.min[a] < box.max[a]))
          b.fail(b.key("max"), std::string("must exceed min on ") + axis[a]);
        if (box.min[a] < -1e-12 || box.max[a] > s.tank[a] + 1e-12)
          b.fail(b.key(box.min[a] < -1e-12 ? "min" : "max"),
                 std::string("column lies outside the tank on ") + axis[a] + " (tank is 0.." +
                     fmt(s.tank[a]) + " m)");
      }
      for (int a = 0; a < 3; ++a) {
        // The same index rule as the generator: the box must hold at least one lattice point.
        const double lo = std::ceil(box.min[a] / s.spacing - 1e-9);
        const double hi =
            std::min(std::floor(box.max[a] / s.spacing + 1e-9), s.tank[a] / s.spacing - 1.0 + 1e-9);
        if (lo > hi)
          b.fail(b.key("max"), std::string("column holds no lattice point on ") + axis[a] +
                                   " (spacing " + fmt(s.spacing) + " m)");
      }
      s.columns.push_back(box);
    }
  }

  {
    ObjectReader t = r.object("time");
    s.dt = t.number("dt", positive, "must be > 0");
    s.end_time = t.number("end", positive, "must be > 0");
    if (s.end_time / s.dt > 1e12)
      t.fail(t.key("end"), "is more than 1e12 time steps (dt = " + fmt(s.dt) + " s)");
    if (s.steps() < 1)
      t.fail(t.key("end"), "must be a whole number of time steps (dt = " + fmt(s.dt) + " s)");
    s.output_interval = t.number("output_interval", positive, "must be > 0");
    if (s.output_every() < 1)
      t.fail(t.key("output_interval"),
             "must be a whole number of time steps (dt = " + fmt(s.dt) + " s)");
    t.finish();
  }

  if (r.has("physics")) {
    ObjectReader p = r.object("physics");
    Physics& ph = s.physics;
    ph.sound_speed = p.number_or("sound_speed", ph.sound_speed, positive, "must be > 0");
    ph.kinematic_viscosity =
        p.number_or("kinematic_viscosity", ph.kinematic_viscosity, non_negative, "must be >= 0");
    ph.density = p.number_or("density", ph.density, positive, "must be > 0");
    if (p.has("gravity")) ph.gravity = p.vec3("gravity");
    ph.radius_ratio = p.number_or(
        "radius_ratio", ph.radius_ratio, [](double v) { return v > 1.0 && v <= 8.0; },
        "must be > 1 (and at most 8)");
    double re = ph.radius_ratio;
    ph.collision_ratio = p.number_or(
        "collision_ratio", ph.collision_ratio, [re](double v) { return v > 0.0 && v < re; },
        "must be > 0 and below radius_ratio");
    ph.restitution = p.number_or(
        "restitution", ph.restitution, [](double v) { return v >= 0.0 && v <= 1.0; },
        "must be within [0, 1]");
    // Particles move between the bucket build and the last neighbour kernel of a step.
    ph.bucket_margin = p.number_or(
        "bucket_margin", ph.bucket_margin, [](double v) { return v > 0.0 && v <= 10.0; },
        "must be > 0 (particles move after the bucket build) and <= 10");
    ph.skip_dry_walls = p.boolean_or("skip_dry_walls", ph.skip_dry_walls);
    if (p.has("terms")) {
      ObjectReader t = p.object("terms");
      ph.viscosity_term = t.boolean_or("viscosity", true);
      ph.collision_term = t.boolean_or("collision", true);
      t.finish();
    }
    p.finish();
  }

  if (r.has("expect")) {
    ObjectReader e = r.object("expect");
    if (e.has("fluid")) s.expect_fluid = e.integer("fluid", 0, "must be >= 0");
    if (e.has("wall")) s.expect_wall = e.integer("wall", 0, "must be >= 0");
    e.finish();
  }
  r.finish();
  return s;
}

Scene load_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path.string(), "(file)", "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  Scene s = parse_scene(ss.str(), path.string());
  s.source = path;
  return s;
}

namespace {

// The textbook's dam-break counts (docs/physics.md, "Particle generation"): a full-width column
// from the tank's corner in an open tank of w wall layers: fluid cx cy cz, wall
// (Nx + 2w)(Ny + 2w)(Nz + 2w) - Nx Ny (Nz + w). Worked out from the rule, not from the generator,
// which must then agree (the expect block).
void expect_dam_break_counts(Scene& s) {
  const auto [nx, ny, nz] = s.cells();
  const Box& c = s.columns.front();
  auto points = [&](double width, int cells) {
    return std::min<long>(static_cast<long>(std::floor(width / s.spacing + 1e-9)) + 1, cells);
  };
  const long w = s.wall_layers;
  s.expect_fluid = points(c.max[0], nx) * ny * points(c.max[2], nz);
  s.expect_wall = (nx + 2 * w) * (ny + 2 * w) * (nz + 2 * w) - long{nx} * ny * (nz + w);
}

// <base>_y<R>: the tank and its column R times as wide in y (weak scaling along x slabs: R ranks,
// each about the base's work). <base>_fine<k>: spacing l0 / k, dt / k (the acoustic Courant
// number c dt / l0 kept) and k times the headroom layers, the same geometry (strong scaling).
// Both only for a dam break: one full-width column from the corner of an open tank.
Scene derived_scene(const Scene& base, const std::string& rule, long factor,
                    const std::string& name) {
  const bool dam_break = !base.closed_top && base.columns.size() == 1 &&
                         base.columns[0].min == std::array<double, 3>{} &&
                         base.columns[0].max[1] >= base.tank[1];
  if (!dam_break)
    throw SceneError(base.source.string(), "(scene rule)",
                     "'" + name + "': the _" + rule +
                         "N rules derive from a dam break (one full-width column from the tank's "
                         "corner, open top), which this scene is not");
  if (factor < 1 || factor > 4096)
    throw SceneError(base.source.string(), "(scene rule)",
                     "'" + name + "': the factor must be within 1 and 4096");
  Scene s = base;
  s.name = name;
  const double k = static_cast<double>(factor);
  if (rule == "y") {
    s.tank[1] *= k, s.columns[0].max[1] = s.tank[1];
    s.description = base.name + " with tank and column " + std::to_string(factor) +
                    " times as wide in y (weak scaling: the same work a rank on " +
                    std::to_string(factor) + " slabs along x)";
  } else {
    s.spacing /= k, s.dt /= k, s.headroom_layers *= factor;
    s.description = base.name + " at spacing l0 / " + std::to_string(factor) + " and dt / " +
                    std::to_string(factor) + " (strong scaling)";
  }
  if (const auto n = s.cells(); n[0] < 1 || n[1] < 1 || n[2] < 1)
    throw SceneError(base.source.string(), "(scene rule)",
                     "'" + name + "': the tank is no whole number of spacings");
  if (s.output_every() < 1 || s.steps() < 1)
    throw SceneError(base.source.string(), "(scene rule)",
                     "'" + name + "': the output interval is no whole number of steps");
  expect_dam_break_counts(s);
  return s;
}

}  // namespace

Scene load_scene(const std::string& name_or_path, const std::filesystem::path& scenes_dir) {
  std::filesystem::path p(name_or_path);
  bool is_path = name_or_path.find('/') != std::string::npos || p.extension() == ".json";
  if (is_path) return load_scene_file(p);
  std::filesystem::path candidate = scenes_dir / (name_or_path + ".json");
  static const std::regex rule("^(.+)_(y|fine)([0-9]+)$");
  if (std::smatch m; !std::filesystem::exists(candidate) &&
                     std::regex_match(name_or_path, m, rule) &&
                     std::filesystem::exists(scenes_dir / (m[1].str() + ".json")))
    return derived_scene(load_scene(m[1].str(), scenes_dir), m[2].str(),
                         std::stol(m[3].str().substr(0, 9)), name_or_path);
  if (!std::filesystem::exists(candidate)) {
    std::string known;
    if (std::filesystem::is_directory(scenes_dir))
      for (const auto& e : std::filesystem::directory_iterator(scenes_dir))
        if (e.path().extension() == ".json") known += " " + e.path().stem().string();
    throw SceneError(candidate.string(), "(scene)",
                     "no scene named '" + name_or_path + "'; known:" + known);
  }
  return load_scene_file(candidate);
}

}  // namespace mps

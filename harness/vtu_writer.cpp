// VTU and PVD writing (little-endian raw appended data, UInt64 block headers).
#include "harness/vtu_writer.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "harness/safe_io.hpp"

namespace mps {

namespace {

struct Block {
  std::string xml;          // the DataArray element
  std::vector<char> bytes;  // its appended payload
};

template <class T>
Block block(const char* vtk_type, const char* name, int components, const std::vector<T>& v,
            std::uint64_t offset) {
  std::ostringstream x;
  x << "<DataArray type=\"" << vtk_type << "\" Name=\"" << name << "\"";
  if (components > 1) x << " NumberOfComponents=\"" << components << "\"";
  x << " format=\"appended\" offset=\"" << offset << "\"/>";
  Block b{x.str(), {}};
  std::uint64_t size = v.size() * sizeof(T);
  b.bytes.resize(sizeof size + size);
  std::memcpy(b.bytes.data(), &size, sizeof size);
  if (size) std::memcpy(b.bytes.data() + sizeof size, v.data(), size);
  return b;
}

// File names are checked scene names, but an attribute is escaped whatever it holds.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  return out;
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const ParticleSet& s, double time) {
  const std::size_t n = s.size();
  std::vector<std::int64_t> ids(n), offsets(n);
  std::vector<std::int32_t> types(s.type.begin(), s.type.end());
  std::vector<std::uint8_t> cell_types(n, 1);  // VTK_VERTEX
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i), offsets[i] = i + 1;

  std::vector<Block> point_data, points, cells;
  std::uint64_t offset = 0;
  auto add = [&offset](std::vector<Block>& to, Block b) {
    offset += b.bytes.size();
    to.push_back(std::move(b));
  };
  std::vector<double> time_value{time};
  add(point_data, block("Int64", "id", 1, ids, offset));
  add(point_data, block("Int32", "type", 1, types, offset));
  add(point_data, block("Float64", "velocity", 3, s.vel, offset));
  add(point_data, block("Float64", "pressure", 1, s.prs, offset));
  add(points, block("Float64", "Points", 3, s.pos, offset));
  add(cells, block("Int64", "connectivity", 1, ids, offset));
  add(cells, block("Int64", "offsets", 1, offsets, offset));
  add(cells, block("UInt8", "types", 1, cell_types, offset));

  std::ostringstream out(std::ios::binary);
  {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << "  <UnstructuredGrid>\n"
        << "    <FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
           "format=\"ascii\">"
        << std::setprecision(17) << time << "</DataArray></FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n";
    auto section = [&out](const char* tag, const std::vector<Block>& blocks) {
      out << "      <" << tag << ">\n";
      for (const auto& b : blocks) out << "        " << b.xml << "\n";
      out << "      </" << tag << ">\n";
    };
    section("PointData", point_data);
    section("Points", points);
    section("Cells", cells);
    out << "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
    for (const auto* group : {&point_data, &points, &cells})
      for (const auto& b : *group)
        out.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
  }
  replace_file(file, out.str());
}

std::string frame_name(const std::string& stem, long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "_%06ld.vtu", step);
  return stem + digits;
}

std::vector<std::filesystem::path> series_files(const std::filesystem::path& dir,
                                                const std::string& stem) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return found;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool frame = name.size() == stem.size() + 11 &&
                       name.compare(0, stem.size() + 1, stem + "_") == 0 &&
                       name.compare(name.size() - 4, 4, ".vtu") == 0 &&
                       name.find_first_not_of("0123456789", stem.size() + 1) == name.size() - 4;
    if (frame || name == stem + ".pvd") found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

PvdSeries::PvdSeries(std::filesystem::path dir, std::string stem)
    : dir_(std::move(dir)), pvd_(dir_ / (stem + ".pvd")), stem_(std::move(stem)) {
  std::filesystem::create_directories(dir_);
}

std::filesystem::path PvdSeries::write(const ParticleSet& state, long step, double time) {
  const std::string name = frame_name(stem_, step);
  const std::filesystem::path file = dir_ / name;
  write_vtu(file, state, time);
  entries_.emplace_back(time, name);
  write_collection();
  return file;
}

void PvdSeries::write_collection() const {
  std::ostringstream out;
  {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
           "byte_order=\"LittleEndian\">\n  <Collection>\n";
    out << std::setprecision(10);
    for (const auto& [t, f] : entries_)
      out << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << xml_escaped(f)
          << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  }
  replace_file(pvd_, out.str());
}

}  // namespace mps

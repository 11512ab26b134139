// ParaView output: one VTK XML UnstructuredGrid (.vtu, raw appended binary) per output step
// and a .pvd collection listing them with their simulated times.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "kernels/particles.hpp"

namespace mps {

// Points with VTK_VERTEX cells; point data: id, type, velocity, pressure. Written whole or not
// at all (harness/safe_io.hpp): IoError on failure, with no partial file left behind.
void write_vtu(const std::filesystem::path& file, const ParticleSet& state, double time);

// <stem>_<step, 6 digits>.vtu
std::string frame_name(const std::string& stem, long step);

// The files of a series already in dir (its .pvd and frames), to refuse mixing two runs.
std::vector<std::filesystem::path> series_files(const std::filesystem::path& dir,
                                                const std::string& stem);

class PvdSeries {
 public:
  // Files are named <stem>_<step>.vtu inside dir; the collection is <stem>.pvd.
  PvdSeries(std::filesystem::path dir, std::string stem);
  // Writes the state and replaces the .pvd atomically, so an interrupted run or a full disk
  // leaves a valid series of the frames written before.
  std::filesystem::path write(const ParticleSet& state, long step, double time);
  const std::filesystem::path& pvd_path() const { return pvd_; }
  std::size_t size() const { return entries_.size(); }

 private:
  void write_collection() const;
  std::filesystem::path dir_, pvd_;
  std::string stem_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace mps

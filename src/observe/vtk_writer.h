#pragma once
// A small writer of VTK's XML formats (UnstructuredGrid .vtu, PolyData .vtp,
// RectilinearGrid .vtr) with the arrays as raw binary appended data (little endian,
// UInt64 block headers), and of .pvd collections. No VTK library: the files are what
// VTK's own XML readers read (tests/observe/vtk_read.py checks them with them).
#include <cstdint>
#include <string>
#include <vector>

namespace porebox {

class VtkXml {
 public:
  enum class Type { unstructured_grid, poly_data, rectilinear_grid };
  // Where an array goes in the file.
  enum class Section { field, point, cell, points, cells, lines, coordinates };

  // unstructured_grid / poly_data: `points` and `cells` (cells: vertices of a .vtu,
  // lines of a .vtp); rectilinear_grid: extent nx x ny cells (points and cells unused).
  VtkXml(Type type, std::size_t points, std::size_t cells);
  void set_extent(int nx, int ny) { nx_ = nx, ny_ = ny; }

  void add(Section s, const std::string& name, const std::vector<double>& v, int components = 1);
  void add(Section s, const std::string& name, const std::vector<std::int32_t>& v, int components = 1);
  void add(Section s, const std::string& name, const std::vector<std::int64_t>& v, int components = 1);
  void add(Section s, const std::string& name, const std::vector<std::uint8_t>& v, int components = 1);

  std::string str() const;  // the whole file

 private:
  struct Array {
    Section section;
    std::string name, type;
    int components;
    std::string bytes;
  };
  void add_raw(Section s, const std::string& name, const char* type, const void* data, std::size_t bytes,
               int components);

  Type type_;
  std::size_t points_, cells_;
  int nx_ = 0, ny_ = 0;
  std::vector<Array> arrays_;
};

// One entry of a .pvd collection: a file (relative to the .pvd) and its time.
struct PvdEntry {
  double time = 0;   // s
  std::string file;
};
std::string pvd_text(const std::vector<PvdEntry>& entries);

}  // namespace porebox

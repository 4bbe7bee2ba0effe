#include "observe/vtk_writer.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace porebox {

namespace {

const char* section_tag(VtkXml::Section s) {
  switch (s) {
    case VtkXml::Section::field: return "FieldData";
    case VtkXml::Section::point: return "PointData";
    case VtkXml::Section::cell: return "CellData";
    case VtkXml::Section::points: return "Points";
    case VtkXml::Section::cells: return "Cells";
    case VtkXml::Section::lines: return "Lines";
    case VtkXml::Section::coordinates: return "Coordinates";
  }
  return "";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}

}  // namespace

VtkXml::VtkXml(Type type, std::size_t points, std::size_t cells) : type_(type), points_(points), cells_(cells) {
  if (!little_endian()) throw std::runtime_error("VTK output: this writer writes little-endian machines only");
}

void VtkXml::add_raw(Section s, const std::string& name, const char* type, const void* data, std::size_t bytes,
                     int components) {
  Array a{s, name, type, components, std::string(static_cast<const char*>(data), bytes)};
  arrays_.push_back(std::move(a));
}

void VtkXml::add(Section s, const std::string& name, const std::vector<double>& v, int components) {
  add_raw(s, name, "Float64", v.data(), v.size() * sizeof(double), components);
}
void VtkXml::add(Section s, const std::string& name, const std::vector<std::int32_t>& v, int components) {
  add_raw(s, name, "Int32", v.data(), v.size() * sizeof(std::int32_t), components);
}
void VtkXml::add(Section s, const std::string& name, const std::vector<std::int64_t>& v, int components) {
  add_raw(s, name, "Int64", v.data(), v.size() * sizeof(std::int64_t), components);
}
void VtkXml::add(Section s, const std::string& name, const std::vector<std::uint8_t>& v, int components) {
  add_raw(s, name, "UInt8", v.data(), v.size(), components);
}

std::string VtkXml::str() const {
  // The appended block of each array: its byte count as UInt64, then its bytes; an
  // array's offset counts from the first block.
  std::vector<std::uint64_t> offsets;
  std::uint64_t at = 0;
  for (const Array& a : arrays_) {
    offsets.push_back(at);
    at += sizeof(std::uint64_t) + a.bytes.size();
  }
  auto section = [&](Section s, const char* indent) {
    std::ostringstream o;
    for (std::size_t i = 0; i < arrays_.size(); ++i) {
      const Array& a = arrays_[i];
      if (a.section != s) continue;
      o << indent << "<DataArray type=\"" << a.type << "\"";
      if (!a.name.empty()) o << " Name=\"" << xml_escape(a.name) << "\"";
      if (a.components != 1) o << " NumberOfComponents=\"" << a.components << "\"";
      if (s == Section::field) o << " NumberOfTuples=\"" << a.bytes.size() / 8 / std::size_t(a.components) << "\"";
      o << " format=\"appended\" offset=\"" << offsets[i] << "\"/>\n";
    }
    return o.str();
  };
  const char* type = type_ == Type::unstructured_grid ? "UnstructuredGrid"
                     : type_ == Type::poly_data       ? "PolyData"
                                                      : "RectilinearGrid";
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type
    << "\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  if (type_ == Type::rectilinear_grid)
    x << "  <" << type << " WholeExtent=\"0 " << nx_ << " 0 " << ny_ << " 0 0\">\n";
  else
    x << "  <" << type << ">\n";
  const std::string field = section(Section::field, "      ");
  if (!field.empty()) x << "    <FieldData>\n" << field << "    </FieldData>\n";
  if (type_ == Type::unstructured_grid)
    x << "    <Piece NumberOfPoints=\"" << points_ << "\" NumberOfCells=\"" << cells_ << "\">\n";
  else if (type_ == Type::poly_data)
    x << "    <Piece NumberOfPoints=\"" << points_ << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << cells_
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  else
    x << "    <Piece Extent=\"0 " << nx_ << " 0 " << ny_ << " 0 0\">\n";
  for (Section s : {Section::point, Section::cell}) {
    const std::string body = section(s, "        ");
    x << "      <" << section_tag(s) << ">\n" << body << "      </" << section_tag(s) << ">\n";
  }
  for (Section s : {Section::points, Section::cells, Section::lines, Section::coordinates}) {
    const std::string body = section(s, "        ");
    if (!body.empty()) x << "      <" << section_tag(s) << ">\n" << body << "      </" << section_tag(s) << ">\n";
  }
  x << "    </Piece>\n  </" << type << ">\n  <AppendedData encoding=\"raw\">\n   _";
  std::string out = x.str();
  for (const Array& a : arrays_) {
    const std::uint64_t n = a.bytes.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    out.append(a.bytes);
  }
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::ostringstream o;
  o.precision(17);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const PvdEntry& e : entries)
    o << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << xml_escape(e.file) << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  return o.str();
}

}  // namespace porebox

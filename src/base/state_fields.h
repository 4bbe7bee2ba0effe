#pragma once
// State written once: a struct whose state a checkpoint keeps names its fields in one
// member
//   template <class V> void fields(V& v) { v("cell_pressure", cell_pressure); ... }
// and the two visitors here walk that list to write it and to read it back, each field
// behind its name, so a reader that meets another field than it expects says which
// (a checkpoint of another layout) instead of reading one value as another. Nested
// records (a struct with fields()) and vectors of them go through the same list.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "base/binary_file.h"

namespace porebox {

// A flat record written as a table row (StateWriter::table) lists its fields as
//   template <class V, class Tag> void fields(V& v, Tag t) { v(t, "radius", radius); ... }
// where the tag is TableRow (the value alone) or ColumnNames (the name alone).
struct TableRow {
  template <class V, class T>
  void operator()(V& v, const char*, T& x) const { v(*this, x); }
};
struct ColumnNames {
  std::vector<std::string>* names;
  template <class V, class T>
  void operator()(V&, const char* key, T&) const { names->push_back(key); }
};

// The column names of a table's record, from its field list.
template <class R>
std::vector<std::string> table_columns() {
  std::vector<std::string> names;
  R r{};
  int unused = 0;
  r.fields(unused, ColumnNames{&names});
  return names;
}

class StateWriter {
 public:
  explicit StateWriter(BinaryWriter& w) : w_(w) {}
  void operator()(const char* key, double& v) { name(key), w_.put<double>(v); }
  void operator()(const char* key, std::int64_t& v) { name(key), w_.put<std::int64_t>(v); }
  void operator()(const char* key, int& v) { name(key), w_.put<std::int64_t>(v); }
  void operator()(const char* key, bool& v) { name(key), w_.put<std::uint8_t>(v ? 1 : 0); }
  void operator()(const char* key, std::string& v) { name(key), w_.str(v); }
  void operator()(const char* key, std::vector<double>& v) { name(key), w_.doubles(v); }
  void operator()(const char* key, std::vector<std::string>& v) {
    name(key);
    w_.put<std::uint64_t>(v.size());
    for (const std::string& x : v) w_.str(x);
  }
  void operator()(const char* key, std::vector<int>& v) {
    name(key);
    w_.put<std::uint64_t>(v.size());
    for (int x : v) w_.put<std::int32_t>(x);
  }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    bool set = v.has_value();
    (*this)(key, set);
    if (set) (*this)(key, *v);
  }
  // Many rows of one flat record (numbers only): its column names once, from its field
  // list, then each row's values in that order.
  template <class R>
  void table(const char* key, std::vector<R>& rows) {
    name(key);
    std::vector<std::string> columns = table_columns<R>();
    (*this)("columns", columns);
    w_.put<std::uint64_t>(rows.size());
    for (R& r : rows) r.fields(*this, TableRow{});
  }
  void operator()(TableRow, double& v) { w_.put<double>(v); }
  void operator()(TableRow, int& v) { w_.put<std::int32_t>(v); }
  template <class R>
  void operator()(const char* key, std::vector<R>& v) {
    name(key);
    w_.put<std::uint64_t>(v.size());
    for (R& r : v) r.fields(*this);
  }
  template <class R, class = std::enable_if_t<std::is_class_v<R>>>
  void operator()(const char* key, R& r) {
    name(key);
    r.fields(*this);
  }

 private:
  void name(const char* key) { w_.str(key); }
  BinaryWriter& w_;
};

class StateReader {
 public:
  explicit StateReader(BinaryReader& r) : r_(r) {}
  void operator()(const char* key, double& v) { name(key), v = r_.get<double>(); }
  void operator()(const char* key, std::int64_t& v) { name(key), v = r_.get<std::int64_t>(); }
  void operator()(const char* key, int& v) { name(key), v = int(r_.get<std::int64_t>()); }
  void operator()(const char* key, bool& v) { name(key), v = r_.get<std::uint8_t>() != 0; }
  void operator()(const char* key, std::string& v) { name(key), v = r_.str(); }
  void operator()(const char* key, std::vector<double>& v) { name(key), v = r_.doubles(); }
  // Lists are read element by element (each at least its 8-byte length or name), so a
  // damaged count fails where the data ends instead of allocating for it.
  void operator()(const char* key, std::vector<std::string>& v) {
    name(key);
    const std::size_t n = r_.count(8);
    v.clear();
    for (std::size_t i = 0; i < n; ++i) v.push_back(r_.str());
  }
  void operator()(const char* key, std::vector<int>& v) {
    name(key);
    v.resize(r_.count(4));
    for (int& x : v) x = r_.get<std::int32_t>();
  }
  // A table (StateWriter::table): its columns must be the record's field list, named in
  // order; then its rows.
  template <class R>
  void table(const char* key, std::vector<R>& rows) {
    name(key);
    std::vector<std::string> columns;
    (*this)("columns", columns);
    const std::vector<std::string> expected = table_columns<R>();
    for (std::size_t k = 0; k < std::max(columns.size(), expected.size()); ++k)
      if (k >= columns.size() || k >= expected.size() || columns[k] != expected[k])
        r_.fail(std::string("table '") + key + "': column '" + (k < columns.size() ? columns[k] : "(none)") +
                "' where '" + (k < expected.size() ? expected[k] : "(none)") + "' belongs");
    rows.resize(r_.count(4 * expected.size()));
    for (R& r : rows) r.fields(*this, TableRow{});
  }
  void operator()(TableRow, double& v) { v = r_.get<double>(); }
  void operator()(TableRow, int& v) { v = r_.get<std::int32_t>(); }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    bool set = false;
    (*this)(key, set);
    v.reset();
    if (!set) return;
    T x{};
    (*this)(key, x);
    v = x;
  }
  template <class R>
  void operator()(const char* key, std::vector<R>& v) {
    name(key);
    const std::size_t n = r_.count(8);
    v.clear();
    for (std::size_t i = 0; i < n; ++i) {
      R r{};
      r.fields(*this);
      v.push_back(std::move(r));
    }
  }
  template <class R, class = std::enable_if_t<std::is_class_v<R>>>
  void operator()(const char* key, R& r) {
    name(key);
    r.fields(*this);
  }

 private:
  void name(const char* key) {
    const std::string found = r_.str();
    if (found != key) r_.fail("field '" + found + "' where '" + key + "' belongs");
  }
  BinaryReader& r_;
};

// A record's fields as bytes, and back (the record's whole layout, names included).
// The writer walks a copy: one field list serves reading and writing, so it takes the
// record as writable.
template <class R>
std::string encode_fields(R record) {
  BinaryWriter w;
  StateWriter v(w);
  record.fields(v);
  return w.bytes();
}

template <class R>
void decode_fields(const std::string& bytes, R& record, const std::string& name, const std::string& kind) {
  BinaryReader r(bytes, 0, bytes.size(), name, kind);
  StateReader v(r);
  record.fields(v);
  if (!r.at_end()) r.fail("data after the last field");
}

}  // namespace porebox

#pragma once
// State written once: a struct whose state a checkpoint keeps names its fields in one
// member
//   template <class V> void fields(V& v) { v("cell_pressure", cell_pressure); ... }
// and the two visitors here walk that list to write it and to read it back, each field
// behind its name, so a reader that meets another field than it expects says which
// (a checkpoint of another layout) instead of reading one value as another. Nested
// records (a struct with fields()) and vectors of them go through the same list.
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "base/binary_file.h"

namespace porebox {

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
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    bool set = v.has_value();
    (*this)(key, set);
    if (set) (*this)(key, *v);
  }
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
template <class R>
std::string encode_fields(const R& record) {
  BinaryWriter w;
  StateWriter v(w);
  const_cast<R&>(record).fields(v);  // the writer only reads the fields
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

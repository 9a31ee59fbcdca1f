#pragma once
/// One field list per config struct (STYLE.md habit 16, Drake's Serialize idea written by hand):
/// a struct's `visitFields(Archive&, Struct&)` names each field once, and the same list reads it
/// from YAML (YamlReadArchive) and writes it back (YamlWriteArchive), so the YAML nesting is the
/// struct nesting and an error names the key the user wrote. A visitor calls
///   a("key", &field)                 a number, flag, string or 3-vector
///   a("key", &field, kEnumNames)     an enum by its name table
///   a.section("key", &sub)           a nested struct as a nested mapping
///   a.inlined(&sub)                  a nested struct's fields in this mapping
/// and may test `A::kReading` for fields stored in another form than the one written (the
/// camera's field of view, its mount angles).
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>

#include "foresight/common/enum_names.h"
#include "foresight/common/types.h"
#include "foresight/io/yaml_reader.h"

namespace foresight::io {

class YamlReadArchive {
 public:
  static constexpr bool kReading = true;
  explicit YamlReadArchive(YamlReader reader) : r_(std::move(reader)) {}

  template <typename T>
  void operator()(const char* key, T* value) {
    r_.read(key, value);
  }
  template <typename E, size_t N>
  void operator()(const char* key, E* value, const EnumNameTable<E, N>& names) {
    r_.read(key, value, names);
  }
  template <typename S>
  void section(const char* key, S* s) {
    YamlReadArchive child(r_.child(key));
    visitFields(child, *s);
    child.finish();
  }
  template <typename S>
  void inlined(S* s) {
    visitFields(*this, *s);
  }
  void finish() const { r_.finish(); }
  /// For checks a visitor makes while reading: the file and the key path.
  const YamlReader& reader() const { return r_; }

 private:
  YamlReader r_;
};

class YamlWriteArchive {
 public:
  static constexpr bool kReading = false;
  explicit YamlWriteArchive(YAML::Emitter* out) : out_(out) {}

  template <typename T>
  void operator()(const char* key, T* value) {
    *out_ << YAML::Key << key << YAML::Value << *value;
  }
  void operator()(const char* key, Vec3d* v) {
    *out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v->x() << v->y()
          << v->z() << YAML::EndSeq;
  }
  template <typename E, size_t N>
  void operator()(const char* key, E* value, const EnumNameTable<E, N>& names) {
    *out_ << YAML::Key << key << YAML::Value << std::string(enumName(names, *value));
  }
  template <typename S>
  void section(const char* key, S* s) {
    *out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    visitFields(*this, *s);
    *out_ << YAML::EndMap;
  }
  template <typename S>
  void inlined(S* s) {
    visitFields(*this, *s);
  }

 private:
  YAML::Emitter* out_;
};

/// Reads `*s` from the mapping `reader` holds (absent keys keep their values); unknown keys and
/// bad values throw std::invalid_argument naming the file and the key path.
template <typename S>
void readFields(YamlReader reader, S* s) {
  YamlReadArchive a(std::move(reader));
  visitFields(a, *s);
  a.finish();
}

/// `s` as a YAML mapping that readFields reads back to the same values (17 significant digits).
template <typename S>
std::string writeFields(S s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  YamlWriteArchive a(&out);
  visitFields(a, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace foresight::io

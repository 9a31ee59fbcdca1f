#include "foresight/io/ply_reader.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "foresight/common/atomic_file.h"

namespace foresight::io {
namespace {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct TypeName {
  const char* name;
  PlyType type;
};
constexpr TypeName kTypeNames[] = {
    {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
    {"uint8", PlyType::kUint8},   {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
    {"ushort", PlyType::kUint16}, {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
    {"int32", PlyType::kInt32},   {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
    {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
    {"float64", PlyType::kFloat64}};

int sizeOf(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8: return 1;
    case PlyType::kInt16:
    case PlyType::kUint16: return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 8;
}

bool isInteger(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

struct Property {
  std::string name;
  PlyType type = PlyType::kFloat32;
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
  int line = 0;
  // Fewest bytes (binary) or tokens (ascii) one instance takes: what a count is checked against.
  int64_t min_bytes() const {
    int64_t n = 0;
    for (const auto& p : properties) n += sizeOf(p.is_list ? p.count_type : p.type);
    return n;
  }
  int64_t min_tokens() const { return int64_t(properties.size()); }
};

enum class Format { kAscii, kBinaryLittle, kBinaryBig };

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// The values of one file's body, read in order; each kind reports where it stands.
class BodyReader {
 public:
  BodyReader(std::string_view body, Format format, int first_line, const std::string& where)
      : body_(body), format_(format), line_(first_line), where_(where) {}

  size_t remaining() const { return body_.size() - pos_; }

  // Reads one value of type `t` as a double (exact for every PLY integer type).
  double value(PlyType t, const char* what) {
    return format_ == Format::kAscii ? asciiValue(t, what) : binaryValue(t, what);
  }

  // Fails unless nothing but (ascii) white space is left.
  void finish() {
    if (format_ != Format::kAscii) {
      if (pos_ != body_.size()) {
        fail(std::to_string(body_.size() - pos_) +
             " bytes follow the last element: the element counts disagree with the data");
      }
      return;
    }
    skipSpace();
    if (pos_ != body_.size()) fail("data follow the last element: the element counts disagree with the data");
  }

  [[noreturn]] void fail(const std::string& what) const {
    const std::string at = format_ == Format::kAscii ? "line " + std::to_string(line_)
                                                      : "byte " + std::to_string(offset());
    throw std::invalid_argument(where_ + ": " + at + ": " + what);
  }

  void setHeaderBytes(size_t n) { header_bytes_ = n; }

 private:
  size_t offset() const { return header_bytes_ + pos_; }

  void skipSpace() {
    while (pos_ < body_.size()) {
      const char c = body_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        break;
      }
      ++pos_;
    }
  }

  double asciiValue(PlyType t, const char* what) {
    skipSpace();
    if (pos_ == body_.size()) fail(std::string("the file ends where ") + what + " was expected (truncated?)");
    size_t end = pos_;
    while (end < body_.size() && body_[end] != ' ' && body_[end] != '\t' && body_[end] != '\r' &&
           body_[end] != '\n') {
      ++end;
    }
    const std::string_view token = body_.substr(pos_, end - pos_);
    const char* first = token.data();
    const char* last = token.data() + token.size();
    double v = 0.0;
    if (isInteger(t)) {
      int64_t i = 0;
      const auto r = std::from_chars(first, last, i);
      if (r.ec != std::errc() || r.ptr != last) {
        fail(std::string(what) + ": '" + std::string(token) + "' is not an integer");
      }
      v = double(i);
      const int bits = 8 * sizeOf(t);
      const bool is_signed = t == PlyType::kInt8 || t == PlyType::kInt16 || t == PlyType::kInt32;
      const double lo = is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
      const double hi = is_signed ? std::ldexp(1.0, bits - 1) - 1 : std::ldexp(1.0, bits) - 1;
      if (v < lo || v > hi) fail(std::string(what) + ": " + std::string(token) + " is out of its type's range");
    } else {
      const auto r = std::from_chars(first, last, v);
      // from_chars reads "nan" and "inf" too: those are refused by the caller as non-finite.
      if ((r.ec != std::errc() && r.ec != std::errc::result_out_of_range) || r.ptr != last) {
        fail(std::string(what) + ": '" + std::string(token) + "' is not a number");
      }
      if (r.ec == std::errc::result_out_of_range) v = std::numeric_limits<double>::infinity();
    }
    pos_ = end;
    return v;
  }

  double binaryValue(PlyType t, const char* what) {
    const int n = sizeOf(t);
    if (remaining() < size_t(n)) fail(std::string("the file ends inside ") + what + " (truncated?)");
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, size_t(n));
    pos_ += size_t(n);
    const bool little = format_ == Format::kBinaryLittle;
    uint64_t u = 0;
    for (int k = 0; k < n; ++k) u |= uint64_t(b[little ? k : n - 1 - k]) << (8 * k);
    switch (t) {
      case PlyType::kInt8: return double(int8_t(uint8_t(u)));
      case PlyType::kUint8: return double(uint8_t(u));
      case PlyType::kInt16: return double(int16_t(uint16_t(u)));
      case PlyType::kUint16: return double(uint16_t(u));
      case PlyType::kInt32: return double(int32_t(uint32_t(u)));
      case PlyType::kUint32: return double(uint32_t(u));
      case PlyType::kFloat32: {
        const uint32_t w = uint32_t(u);
        float f;
        std::memcpy(&f, &w, 4);
        return double(f);
      }
      case PlyType::kFloat64: {
        double d;
        std::memcpy(&d, &u, 8);
        return d;
      }
    }
    return 0.0;
  }

  std::string_view body_;
  Format format_;
  size_t pos_ = 0;
  size_t header_bytes_ = 0;
  int line_;
  const std::string& where_;
};

std::optional<PlyType> typeNamed(std::string_view name) {
  for (const auto& t : kTypeNames) {
    if (name == t.name) return t.type;
  }
  return std::nullopt;
}

int64_t parseCount(std::string_view s) {
  int64_t n = -1;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return -1;
  return n;
}

[[noreturn]] void headerFail(const std::string& where, int line, const std::string& what) {
  throw std::invalid_argument(where + ": line " + std::to_string(line) + ": " + what);
}

}  // namespace

TriangleMesh parsePly(std::string_view bytes, const std::string& where) {
  auto fail = [&where](int line, const std::string& what) { headerFail(where, line, what); };
  // Header: lines up to end_header, within the first kMaxPlyHeaderBytes.
  std::vector<Element> elements;
  std::optional<Format> format;
  size_t pos = 0;
  int line = 0;
  bool ended = false;
  while (!ended) {
    // A header line without its newline is a header cut short, whatever it says.
    if (pos >= bytes.size() || pos > size_t(kMaxPlyHeaderBytes) ||
        bytes.find('\n', pos) == std::string_view::npos) {
      throw std::invalid_argument(where + ": no 'end_header' line within the first " +
                                  std::to_string(kMaxPlyHeaderBytes) +
                                  " bytes: not a PLY file or a truncated header");
    }
    const size_t nl = bytes.find('\n', pos);
    const size_t end = nl == std::string_view::npos ? bytes.size() : nl;
    const std::string_view text = bytes.substr(pos, end - pos);
    pos = nl == std::string_view::npos ? bytes.size() : nl + 1;
    ++line;
    const auto t = tokens(text);
    if (line == 1) {
      if (t.size() != 1 || t[0] != "ply") fail(1, "expected 'ply' (not a PLY file)");
      continue;
    }
    if (t.empty()) continue;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (format) fail(line, "a second 'format' line");
      if (t.size() != 3 || t[2] != "1.0") fail(line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (t[1] == "ascii") {
        format = Format::kAscii;
      } else if (t[1] == "binary_little_endian") {
        format = Format::kBinaryLittle;
      } else if (t[1] == "binary_big_endian") {
        format = Format::kBinaryBig;
      } else {
        fail(line, "unknown format '" + std::string(t[1]) +
                       "', allowed: ascii, binary_little_endian, binary_big_endian");
      }
    } else if (t[0] == "element") {
      if (t.size() != 3) fail(line, "expected 'element NAME COUNT'");
      const int64_t n = parseCount(t[2]);
      if (n < 0) fail(line, "element count '" + std::string(t[2]) + "' is not a non-negative integer");
      for (const auto& e : elements) {
        if (e.name == t[1]) fail(line, "element '" + std::string(t[1]) + "' is declared twice");
      }
      const int64_t limit = t[1] == "vertex" ? kMaxPlyVertices : kMaxPlyFaces;
      if (n > limit) {
        fail(line, "element '" + std::string(t[1]) + "' count " + std::to_string(n) +
                       " exceeds the limit of " + std::to_string(limit));
      }
      elements.push_back(Element{std::string(t[1]), n, {}, line});
    } else if (t[0] == "property") {
      if (elements.empty()) fail(line, "a property before any element");
      Property p;
      if (t.size() == 5 && t[1] == "list") {
        const auto count_type = typeNamed(t[2]);
        const auto index_type = typeNamed(t[3]);
        if (!count_type || !index_type) fail(line, "unknown property type in list");
        if (!isInteger(*count_type)) fail(line, "a list's count type must be an integer type");
        p = Property{std::string(t[4]), *index_type, true, *count_type};
      } else if (t.size() == 3) {
        const auto type = typeNamed(t[1]);
        if (!type) {
          fail(line, "unknown property type '" + std::string(t[1]) +
                         "', allowed: char uchar short ushort int uint float double (or int8 … float64)");
        }
        p = Property{std::string(t[2]), *type, false, PlyType::kUint8};
      } else {
        fail(line, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      for (const auto& q : elements.back().properties) {
        if (q.name == p.name) fail(line, "property '" + p.name + "' is declared twice");
      }
      elements.back().properties.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
    } else {
      fail(line, "unknown header keyword '" + std::string(t[0]) +
                     "', allowed: format, comment, obj_info, element, property, end_header");
    }
  }
  if (!format) throw std::invalid_argument(where + ": the header has no 'format' line");

  // Which properties carry the mesh.
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int x = -1, y = -1, z = -1, indices = -1;
  for (const auto& e : elements) {
    if (e.count > 0 && e.properties.empty()) {
      fail(e.line, "element '" + e.name + "' has instances but no properties");
    }
    if (e.name == "vertex") {
      vertex = &e;
      for (int k = 0; k < int(e.properties.size()); ++k) {
        const Property& p = e.properties[size_t(k)];
        if (p.is_list) continue;
        if (p.name == "x") x = k;
        if (p.name == "y") y = k;
        if (p.name == "z") z = k;
      }
      if (x < 0 || y < 0 || z < 0) fail(e.line, "element 'vertex' needs scalar properties x, y and z");
    } else if (e.name == "face") {
      face = &e;
      for (int k = 0; k < int(e.properties.size()); ++k) {
        const Property& p = e.properties[size_t(k)];
        if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = k;
      }
      if (indices < 0) fail(e.line, "element 'face' needs a list property vertex_indices");
      if (!isInteger(e.properties[size_t(indices)].type)) {
        fail(e.line, "vertex_indices must have an integer type");
      }
    }
  }
  if (!vertex || !face) {
    throw std::invalid_argument(where + ": the header declares no " +
                                std::string(!vertex ? "'vertex'" : "'face'") + " element");
  }

  // Each element's count must fit in the bytes left, before anything is sized by it.
  const std::string_view body = bytes.substr(pos);
  BodyReader in(body, *format, line + 1, where);
  in.setHeaderBytes(pos);
  {
    int64_t need = 0;
    for (const auto& e : elements) {
      const int64_t each = *format == Format::kAscii ? 2 * e.min_tokens() : e.min_bytes();
      need += e.count * each;
    }
    if (*format == Format::kAscii) need -= 1;  // the last token needs no separator
    if (need > int64_t(body.size())) {
      throw std::invalid_argument(where + ": the header's element counts need at least " +
                                  std::to_string(need) + " bytes of data, the file has " +
                                  std::to_string(body.size()) + " (truncated, or wrong counts)");
    }
  }

  TriangleMesh mesh;
  mesh.vertices.reserve(size_t(vertex->count));
  mesh.triangles.reserve(size_t(face->count));
  std::vector<int64_t> polygon;
  for (const auto& e : elements) {
    for (int64_t i = 0; i < e.count; ++i) {
      Vec3f v = Vec3f::Zero();
      for (int k = 0; k < int(e.properties.size()); ++k) {
        const Property& p = e.properties[size_t(k)];
        if (!p.is_list) {
          const double value = in.value(p.type, "a property value");
          if (&e == vertex && (k == x || k == y || k == z)) {
            v[k == x ? 0 : k == y ? 1 : 2] = float(value);
          }
          continue;
        }
        const double count = in.value(p.count_type, "a list count");
        if (count < 0) in.fail("a negative list count");
        // A count larger than the bytes left is a truncated file, found before the loop.
        const double room = *format == Format::kAscii ? double(in.remaining() + 1) / 2.0
                                                      : double(in.remaining()) / sizeOf(p.type);
        if (count > room) in.fail("a list of " + std::to_string(int64_t(count)) + " values runs past the end of the file");
        const bool is_face = &e == face && k == indices;
        if (is_face) polygon.clear();
        for (int64_t j = 0; j < int64_t(count); ++j) {
          const double value = in.value(p.type, "a list value");
          if (is_face) polygon.push_back(int64_t(value));
        }
        if (!is_face || polygon.size() < 3) continue;  // points and lines carry no surface
        for (size_t j = 0; j < polygon.size(); ++j) {
          if (polygon[j] < 0 || polygon[j] >= vertex->count) {
            in.fail("face " + std::to_string(i) + " indexes vertex " + std::to_string(polygon[j]) +
                    ", outside [0, " + std::to_string(vertex->count - 1) + "]");
          }
        }
        if (int64_t(mesh.triangles.size() + polygon.size() - 2) > kMaxPlyFaces) {
          in.fail("more than " + std::to_string(kMaxPlyFaces) + " triangles");
        }
        for (size_t j = 1; j + 1 < polygon.size(); ++j) {
          mesh.triangles.emplace_back(int(polygon[0]), int(polygon[j]), int(polygon[j + 1]));
        }
      }
      if (&e == vertex) {
        if (!v.allFinite()) {
          in.fail("vertex " + std::to_string(i) + " is not finite (or exceeds float range)");
        }
        mesh.vertices.push_back(v);
      }
    }
  }
  in.finish();
  if (mesh.triangles.empty()) throw std::invalid_argument(where + ": contains no triangle");
  return mesh;
}

TriangleMesh readPly(const std::filesystem::path& path) {
  return parsePly(readInputFile(path), path.string());
}

}  // namespace foresight::io

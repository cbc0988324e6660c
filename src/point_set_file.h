// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line tool's point set files: PLY / XYZ / OFF read into a Point_set_3 (every
// property kept) and written back, through CGAL's own readers and writers, with the checks that
// CGAL 5.5 does not make; LAS through las_file.h (CGAL's LAS reader needs LASlib, which Debian
// does not package). Measured on CGAL 5.5.1:
//  - its PLY filler assigns x, y, z (and nx, ny, nz) through a dynamic_cast to float or double
//    whose result it does not check: integer coordinates, or float and double mixed, crash it;
//    here those six properties are renamed in the header handed to CGAL, read as the plain
//    properties they then are, and converted to the points (and normals) afterwards;
//  - it reserves the declared vertex count before reading any data (4000000000 ends in
//    std::bad_alloc, -5 wraps around): counts are checked against the file size first;
//  - its OFF point reader skips a vertex line it cannot parse ("nan nan nan") without a word, and
//    its ascii number parser turns 1e400 into infinity: every text line is checked here, by its
//    line number, and so is every point read;
//  - its XYZ writer for a Point_set_3 dereferences a normal map that a set without normals does
//    not have: XYZ is written by its writer for point ranges instead.
// Every refusal is an Error whose message names the file, says what is wrong and what to do.
#ifndef INTRINSIC_SIMPLIFY_POINT_SET_FILE_H
#define INTRINSIC_SIMPLIFY_POINT_SET_FILE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/IO/write_xyz_points.h>

#include "las_file.h"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <set>
#include <stdexcept>
#include <system_error>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace point_set_file {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3> Point_set;

struct Error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

enum class Format { ply, xyz, off, las };

inline std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

// The format is told by the extension (any case), as CGAL's read_point_set() does, but an unknown
// one is refused up front: CGAL would only say that it read no points, or wrote nothing, after the
// computation.
inline Format format_of(const std::string& path, const std::string& role)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".ply") return Format::ply;
  if (ext == ".xyz") return Format::xyz;
  if (ext == ".off") return Format::off;
  if (ext == ".las") return Format::las;
  if (ext == ".laz")
    throw Error(role + " " + in_quotes(path) + ": " + las_file::laz_message() +
                (role == "input" ? " (laszip -i in.laz -o in.las)" : "; write .las"));
  throw Error(role + " " + in_quotes(path) + ": " +
              (ext.empty() ? std::string("no file extension") : "unknown format " + in_quotes(ext)) +
              "; the name must end in .ply, .xyz, .off or .las");
}

// Both paths name the same file (an existing file through any link, or the same path to be).
inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(a, ea), cb = std::filesystem::weakly_canonical(b, eb);
  return !ea && !eb && ca == cb;
}

// The input must be a readable, non-empty regular file: CGAL reports a missing file, a directory
// or an empty file only as "no points". Returns its size in bytes.
inline std::uintmax_t check_input_file(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw Error("cannot open input " + in_quotes(path) + ": " + (ec ? ec.message() : "No such file or directory"));
  if (fs::is_directory(st))
    throw Error("input " + in_quotes(path) + " is a directory; give a point set file (.ply, .xyz, .off or .las)");
  if (!fs::is_regular_file(st))
    throw Error("input " + in_quotes(path) + " is not a regular file; give a point set file (.ply, .xyz, .off or .las)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error("cannot open input " + in_quotes(path) + ": " + ec.message());
  if (size == 0) throw Error("input " + in_quotes(path) + " is empty (0 bytes): it holds no points");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw Error("cannot open input " + in_quotes(path) + ": " + std::strerror(errno));
  return size;
}

namespace internal {

// ------------------------------------------------------------------------------------------------
// Text lines (XYZ, OFF)

// White space as std::isspace() in the "C" locale, without its call per character.
inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

inline bool is_blank(const std::string& line) { return std::all_of(line.begin(), line.end(), is_space); }

// The white-space separated tokens of a line, as views into it, into `out` (no allocation per
// line: files have millions of lines).
inline void tokens(const std::string& line, std::vector<std::string_view>& out)
{
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > b) out.emplace_back(line.data() + b, i - b);
  }
}

inline std::vector<std::string_view> tokens(const std::string& line)
{
  std::vector<std::string_view> out;
  tokens(line, out);
  return out;
}

enum class Number { finite, non_finite, not_a_number };

inline bool equal_ignoring_case(std::string_view a, const char* b)
{
  const std::size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower((unsigned char)a[i]) != b[i]) return false;
  return true;
}

// A number as CGAL's ascii readers take it (digits, sign, point, exponent), parsed in full; "nan",
// "inf" and a value beyond the doubles (CGAL reads 1e400 as infinity) are non-finite.
inline Number classify(std::string_view t)
{
  const std::string_view u = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? t.substr(1) : t;
  if (equal_ignoring_case(u, "nan") || equal_ignoring_case(u, "inf") || equal_ignoring_case(u, "infinity"))
    return Number::non_finite;
  if (t.empty() || t.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return Number::not_a_number;
  // from_chars: no locale, no copy, several times faster than strtod; it takes no '+'.
  const std::string_view digits = t[0] == '+' ? t.substr(1) : t;
  double v = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (r.ptr != digits.data() + digits.size() || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    return Number::not_a_number;
  if (r.ec == std::errc::result_out_of_range) {  // beyond the doubles, or below them (then 0)
    char* end = nullptr;
    v = std::strtod(std::string(t).c_str(), &end);
  }
  return std::isfinite(v) ? Number::finite : Number::non_finite;
}

inline bool is_count(std::string_view token)
{
  return !token.empty() && token.size() <= 19 && token.find_first_not_of("0123456789") == std::string_view::npos;
}

inline std::uint64_t to_count(std::string_view token) { return std::strtoull(std::string(token).c_str(), nullptr, 10); }

// One point line of XYZ or OFF: x y z, or x y z nx ny nz (required when normals_required), every
// value finite. CGAL would stop at a bad value with a line number counted its own way, or (OFF)
// skip the line without a word.
inline void check_point_line(const std::string& path, std::size_t line_number, const std::string& line,
                             bool normals_required)
{
  thread_local std::vector<std::string_view> t;
  tokens(line, t);
  // The message is made only when needed: this runs once per line.
  auto where = [&] { return "input " + in_quotes(path) + ", line " + std::to_string(line_number) + ": "; };
  const char* const shape = normals_required ? "x y z nx ny nz" : "x y z or x y z nx ny nz";
  if (t.size() < 3) throw Error(where() + "expected a point (" + std::string(shape) + "), got " + in_quotes(line));
  auto check = [&](std::size_t i, const char* what) {
    const Number n = classify(t[i]);
    if (n == Number::non_finite)
      throw Error(where() + "non-finite " + what + " " + in_quotes(t[i]) + "; every value must be a finite number");
    if (n == Number::not_a_number)
      throw Error(where() + in_quotes(t[i]) + " is not a number; expected a point (" + std::string(shape) + ")");
  };
  for (std::size_t i = 0; i < 3; ++i) check(i, "coordinate");
  const bool has_normal = t.size() > 3 && classify(t[3]) != Number::not_a_number;
  if (normals_required && !has_normal) throw Error(where() + "expected a normal after the point (" + std::string(shape) + ")");
  if (!has_normal) return;
  if (t.size() < 6) throw Error(where() + std::to_string(t.size()) + " numbers; expected " + shape);
  for (std::size_t i = 3; i < 6; ++i) check(i, "normal coordinate");
}

// XYZ as CGAL's reader takes it: a line that is blank or starts with '#' is skipped, any other is
// a point, but for a first line holding only the number of points. Returns the number of point
// lines; a count on the first line must agree with it.
inline std::uint64_t scan_xyz(const std::string& path, std::istream& in)
{
  std::string line;
  std::uint64_t points = 0, declared = 0;
  bool has_count = false;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    // CGAL trims spaces only: a line of other white space (a lone '\r' of a CRLF file) is an error
    // to it, reported here with its line number.
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    if (is_blank(line))
      throw Error("input " + in_quotes(path) + ", line " + std::to_string(number) +
                  ": a blank line of tabs or carriage returns, which CGAL's XYZ reader refuses; remove it");
    if (number == 1 && tokens(line).size() == 1 && is_count(tokens(line)[0])) {
      const std::vector<std::string_view> t = tokens(line);
      has_count = true;
      declared = to_count(t[0]);
      continue;
    }
    check_point_line(path, number, line, false);
    ++points;
  }
  if (has_count && declared != points)
    throw Error("input " + in_quotes(path) + ": its first line declares " + std::to_string(declared) +
                " points, the file holds " + std::to_string(points) + " point lines; fix the count or remove that line");
  return points;
}

// OFF as CGAL 5.5's point reader takes it: "OFF" or "NOFF" alone on the first line, then
// "V F E", then V vertex lines; lines that are empty or start with '#' are skipped. Returns V.
inline std::uint64_t scan_off(const std::string& path, std::istream& in)
{
  std::string line, signature;
  std::uint64_t declared = 0, vertices = 0;
  std::size_t significant = 0, number = 0;
  const std::string file = "input " + in_quotes(path);
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    // Past the header CGAL skips any line it cannot parse; within it, it fails on one.
    if (is_blank(line) || line[line.find_first_not_of(" \t")] == '#') {
      if (significant < 2)
        throw Error(file + ", line " + std::to_string(number) +
                    ": a blank or indented comment line within the OFF header, which CGAL refuses; remove it");
      continue;
    }
    const std::vector<std::string_view> t = tokens(line);
    ++significant;
    if (significant == 1) {
      signature = t[0];
      if (signature != "OFF" && signature != "NOFF")
        throw Error(file + ", line " + std::to_string(number) + ": expected the header 'OFF' or 'NOFF', got " +
                    in_quotes(line) + " (CGAL reads no other OFF variant for point sets)");
      if (t.size() > 1)
        throw Error(file + ", line " + std::to_string(number) + ": CGAL's OFF reader expects '" + signature +
                    "' alone on its line; put the counts 'V F E' on the next line");
    } else if (significant == 2) {
      if (t.size() < 3 || !is_count(t[0]) || !is_count(t[1]) || !is_count(t[2]))
        throw Error(file + ", line " + std::to_string(number) +
                    ": expected the counts 'V F E' (three non-negative integers), got " + in_quotes(line));
      declared = to_count(t[0]);
      if (declared == 0) throw Error(file + ": the header declares 0 vertices; the file holds no points");
    } else {
      check_point_line(path, number, line, signature == "NOFF");
      if (++vertices == declared) return declared;
    }
  }
  if (significant < 2) throw Error(file + ": no OFF header ('OFF' then 'V F E'); not an OFF file");
  throw Error(file + ": the header declares " + std::to_string(declared) + " vertices, the file holds " +
              std::to_string(vertices) + "; fix the count on the line after 'OFF' or the file");
}

// ------------------------------------------------------------------------------------------------
// PLY header

struct Ply_property
{
  std::string type, name, count_type;  // count_type: the length's type of a list, empty otherwise
  std::size_t line = 0;                // index in Ply_header::lines
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Ply_property> properties;
};

struct Ply_header
{
  std::string format;              // ascii, binary_little_endian or binary_big_endian
  std::vector<std::string> lines;  // as in the file, without their '\n'
  std::vector<Ply_element> elements;
  std::uint64_t bytes = 0;         // up to and with the '\n' of end_header
};

// Bytes of a PLY scalar type, 0 for a name that is not one (CGAL reads these only).
inline std::size_t ply_type_size(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// Reads the header line by line with a bound, so that a file that is not PLY, or has no
// end_header, is not read whole as one header line.
inline Ply_header read_ply_header(const std::string& path, std::istream& in)
{
  const std::string file = "input " + in_quotes(path);
  constexpr std::size_t max_line = 1 << 16, max_header = std::size_t(1) << 24;
  Ply_header h;
  std::string line;
  bool ended = false;
  for (int c; !ended && (c = in.get()) != std::char_traits<char>::eof();) {
    ++h.bytes;
    if (c != '\n') {
      line += char(c);
      if (line.size() > max_line || h.bytes > max_header)
        throw Error(file + ": no end_header line within the first " + std::to_string(h.bytes) +
                    " bytes; not a PLY file, or a damaged header");
      continue;
    }
    h.lines.push_back(line);
    line.clear();
    const std::vector<std::string_view> t = tokens(h.lines.back());  // views, used in this pass only
    const std::string at = file + ", header line " + std::to_string(h.lines.size()) + ": ";
    if (h.lines.size() == 1) {
      if (t.size() != 1 || t[0] != "ply") throw Error(file + ": its first line is not 'ply'; not a PLY file");
    } else if (h.lines.size() == 2) {
      if (t.size() < 3 || t[0] != "format" ||
          (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        throw Error(at + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0', got " +
                    in_quotes(h.lines.back()));
      h.format = t[1];
    } else if (t.empty()) {
      throw Error(at + "empty line in the header");
    } else if (t[0] == "element") {
      if (t.size() < 3) throw Error(at + "expected 'element NAME COUNT', got " + in_quotes(h.lines.back()));
      if (!is_count(t[2]))
        throw Error(at + "the " + std::string(t[1]) + " count " + in_quotes(t[2]) +
                    " is not a non-negative integer; fix the 'element " + std::string(t[1]) + "' line");
      h.elements.push_back(Ply_element{std::string(t[1]), to_count(t[2]), {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) throw Error(at + "a property before any element; fix the header");
      Ply_property p;
      p.line = h.lines.size() - 1;
      if (t.size() >= 5 && t[1] == "list") {
        p.count_type = t[2];
        p.type = t[3];
        p.name = t[4];
      } else if (t.size() >= 3 && t[1] != "list") {
        p.type = t[1];
        p.name = t[2];
      } else {
        throw Error(at + "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME', got " +
                    in_quotes(h.lines.back()));
      }
      for (const std::string& type : {p.count_type, p.type})
        if (!type.empty() && ply_type_size(type) == 0)
          throw Error(at + "property type " + in_quotes(type) + " is not one CGAL reads (char, uchar, short, ushort, "
                      "int, uint, float, double, or int8 ... float64)");
      if (!p.count_type.empty() && p.count_type.find("float") != std::string::npos)
        throw Error(at + "a list length must be an integer type, got " + in_quotes(p.count_type));
      h.elements.back().properties.push_back(p);
    } else if (t[0] == "end_header") {
      ended = true;
    }  // comment, obj_info and other lines: CGAL ignores them, so do we
  }
  if (!ended) throw Error(file + ": the PLY header has no end_header line; the file is truncated or not PLY");
  return h;
}

inline bool is_vertex_element(const Ply_element& e) { return e.name == "vertex" || e.name == "vertices"; }

// The one vertex element, with scalar x, y, z and no property name that Point_set_3 keeps for
// itself or that comes twice (CGAL would merge or mistype them).
inline const Ply_element& check_vertex_element(const std::string& path, const Ply_header& h)
{
  const std::string file = "input " + in_quotes(path);
  const Ply_element* vertex = nullptr;
  for (const Ply_element& e : h.elements)
    if (is_vertex_element(e)) {
      if (vertex) throw Error(file + ": two vertex elements in the PLY header; keep one");
      vertex = &e;
    }
  if (!vertex) throw Error(file + ": the PLY header declares no 'element vertex'; the file holds no points");
  if (vertex->count == 0) throw Error(file + ": the PLY header declares 0 vertices; the file holds no points");
  std::set<std::string> names;
  for (const Ply_property& p : vertex->properties) {
    if (!names.insert(p.name).second)
      throw Error(file + ": vertex property " + in_quotes(p.name) + " is declared twice; rename one");
    if (p.name == "index" || p.name == "point" || p.name == "normal" || p.name.rfind("intrinsic_simplify:", 0) == 0)
      throw Error(file + ": vertex property " + in_quotes(p.name) +
                  " has a name that Point_set_3 keeps for itself; rename it");
    const bool coordinate = p.name == "x" || p.name == "y" || p.name == "z" || p.name == "nx" ||
                            p.name == "ny" || p.name == "nz";
    if (coordinate && !p.count_type.empty())
      throw Error(file + ": vertex property " + in_quotes(p.name) + " is a list; coordinates must be scalars");
  }
  for (const char* c : {"x", "y", "z"})
    if (!names.count(c))
      throw Error(file + ": the PLY vertices have no '" + c + "' property (they need x, y and z); the file has " +
                  (names.empty() ? std::string("no vertex properties") : "only: " + [&] {
                    std::string list;
                    for (const Ply_property& p : vertex->properties) list += (list.empty() ? "" : ", ") + p.name;
                    return list;
                  }()));
  return *vertex;
}

// The declared counts must fit in the data after the header before anything allocates for them:
// in ascii every value takes a character and a separator (the last may end the file); in binary a
// scalar takes its type's bytes, a list at least its length's.
inline void check_ply_sizes(const std::string& path, const Ply_header& h, std::uintmax_t file_size)
{
  const bool ascii = h.format == "ascii";
  const std::uintmax_t data = file_size - h.bytes;
  std::uintmax_t used = 0;
  for (const Ply_element& e : h.elements) {
    std::uintmax_t per_item = 0;
    for (const Ply_property& p : e.properties)
      per_item += ascii ? 2 : (p.count_type.empty() ? ply_type_size(p.type) : ply_type_size(p.count_type));
    if (per_item == 0 || e.count == 0) continue;
    const std::uintmax_t room = data > used ? data - used + (ascii ? 1 : 0) : 0;
    if (e.count > room / per_item) {
      const bool lists = std::any_of(e.properties.begin(), e.properties.end(),
                                     [](const Ply_property& p) { return !p.count_type.empty(); });
      const std::string items = is_vertex_element(e) ? "vertices" : in_quotes(e.name) + " elements";
      throw Error("input " + in_quotes(path) + ": the PLY header declares " + std::to_string(e.count) + " " + items +
                  " of " + (lists ? "at least " : "") + std::to_string(per_item) +
                  " bytes each (" + h.format + (ascii ? ": a character and a separator per value" : "") +
                  "), but the " + std::to_string(data) + " bytes after the header" +
                  (used ? " and the elements before it" : "") + " can hold at most " +
                  std::to_string(room / per_item) + "; the file is truncated or its 'element " + e.name +
                  "' count is wrong");
    }
    used += e.count * per_item;
  }
}

// The header handed to CGAL, with the coordinate and normal properties of the vertices renamed so
// that CGAL reads them as plain properties of their own type (see the top of this file).
const char* const renamed[] = {"x", "y", "z", "nx", "ny", "nz"};
inline std::string temporary_name(const std::string& name) { return "intrinsic_simplify:" + name; }

inline std::string header_for_cgal(const Ply_header& h, const Ply_element& vertex)
{
  std::vector<std::string> lines = h.lines;
  for (const Ply_property& p : vertex.properties)
    if (std::find(std::begin(renamed), std::end(renamed), p.name) != std::end(renamed))
      lines[p.line] = "property " + p.type + " " + temporary_name(p.name);
  std::string text;
  for (const std::string& l : lines) text += l + '\n';
  return text;
}

// Serves a string, then the rest of another stream buffer: CGAL reads the rewritten header and
// then the file's data in place, without a copy of the file.
class Prefixed_streambuf : public std::streambuf
{
  std::string head_;
  std::streambuf* tail_;
  bool head_served_ = false;
  std::vector<char> buffer_ = std::vector<char>(1 << 16);

protected:
  int_type underflow() override
  {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    if (!head_served_) {
      head_served_ = true;
      if (!head_.empty()) {
        setg(&head_[0], &head_[0], &head_[0] + head_.size());
        return traits_type::to_int_type(*gptr());
      }
    }
    const std::streamsize n = tail_->sgetn(buffer_.data(), std::streamsize(buffer_.size()));
    if (n <= 0) return traits_type::eof();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + n);
    return traits_type::to_int_type(*gptr());
  }

public:
  Prefixed_streambuf(std::string head, std::streambuf* tail) : head_(std::move(head)), tail_(tail) {}
};

// Calls f(map) with the property `name` in the type CGAL created it with (the PLY scalar types).
template <typename T, typename F>
bool visit_as(Point_set& points, const std::string& name, F& f)
{
  auto found = points.template property_map<T>(name);
  if (!found.second) return false;
  f(found.first);
  return true;
}

template <typename F>
bool visit_ply_property(Point_set& points, const std::string& name, F f)
{
  return visit_as<std::int8_t>(points, name, f) || visit_as<std::uint8_t>(points, name, f) ||
         visit_as<std::int16_t>(points, name, f) || visit_as<std::uint16_t>(points, name, f) ||
         visit_as<std::int32_t>(points, name, f) || visit_as<std::uint32_t>(points, name, f) ||
         visit_as<float>(points, name, f) || visit_as<double>(points, name, f);
}

// The values of a renamed property as doubles; the property itself is removed.
inline std::vector<double> take_property(Point_set& points, const std::string& name)
{
  std::vector<double> values;
  values.reserve(points.size());
  visit_ply_property(points, name, [&](auto& map) {
    for (auto it = points.begin(); it != points.end(); ++it) values.push_back(double(map[*it]));
    points.remove_property_map(map);
  });
  return values;
}

// A renamed property given back its own name, in its own type (a lone nx, say, is not a normal).
inline void restore_property(Point_set& points, const std::string& name)
{
  visit_ply_property(points, temporary_name(name), [&](auto& map) {
    typedef typename std::decay_t<decltype(map)>::value_type T;
    auto restored = points.template add_property_map<T>(name, T()).first;
    for (auto it = points.begin(); it != points.end(); ++it) restored[*it] = map[*it];
    points.remove_property_map(map);
  });
}

inline void fill_points_and_normals(Point_set& points, const Ply_element& vertex)
{
  const std::vector<double> x = take_property(points, temporary_name("x")),
                            y = take_property(points, temporary_name("y")),
                            z = take_property(points, temporary_name("z"));
  if (x.size() != points.size() || y.size() != points.size() || z.size() != points.size())
    throw std::logic_error("point_set_file: CGAL did not read the coordinates as plain properties");
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) points.point(*it) = Kernel::Point_3(x[i], y[i], z[i]);
  std::set<std::string> names;
  for (const Ply_property& p : vertex.properties) names.insert(p.name);
  if (names.count("nx") && names.count("ny") && names.count("nz")) {
    const std::vector<double> nx = take_property(points, temporary_name("nx")),
                              ny = take_property(points, temporary_name("ny")),
                              nz = take_property(points, temporary_name("nz"));
    points.add_normal_map();
    i = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++i)
      points.normal(*it) = Kernel::Vector_3(nx[i], ny[i], nz[i]);
  } else {
    for (const char* n : {"nx", "ny", "nz"})
      if (names.count(n)) restore_property(points, n);
  }
}

inline void read_ply(const std::string& path, std::ifstream& in, std::uintmax_t file_size, Point_set& points,
                     std::string& comments)
{
  const std::string file = "input " + in_quotes(path);
  const Ply_header h = read_ply_header(path, in);
  const Ply_element& vertex = check_vertex_element(path, h);
  check_ply_sizes(path, h, file_size);
  Prefixed_streambuf buffer(header_for_cgal(h, vertex), in.rdbuf());
  std::istream is(&buffer);
  if (!CGAL::IO::read_PLY(is, points, comments) || points.size() != vertex.count)
    throw Error(file + ": cannot parse the PLY data after " + std::to_string(points.size()) + " of " +
                std::to_string(vertex.count) + " vertices: a value is missing, or is not a number of its declared "
                "type (nan, inf and out-of-range values are refused)");
  // Data beyond the declared counts means that the header does not describe the file.
  if (h.format == "ascii") is >> std::ws;
  if (is.peek() != std::char_traits<char>::eof()) {
    std::uintmax_t extra = 0;
    while (is.get() != std::char_traits<char>::eof()) ++extra;
    throw Error(file + ": " + std::to_string(extra) + " bytes of data after the " + std::to_string(vertex.count) +
                " declared vertices (and any other elements); the header's counts do not match the file");
  }
  fill_points_and_normals(points, vertex);
}

}  // namespace internal

// Reads `path` into `points` (which must be empty), the format told by its extension, or throws an
// Error. The number of points read is the number declared (PLY and OFF headers; for XYZ the point
// lines), every coordinate finite. `comments` receives the PLY header's comments.
inline void read(const std::string& path, Point_set& points, std::string& comments)
{
  const std::uintmax_t size = check_input_file(path);
  const Format format = format_of(path, "input");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open input " + in_quotes(path) + ": " + std::strerror(errno));
  const std::string file = "input " + in_quotes(path);
  std::uint64_t declared = 0;
  if (format == Format::ply) {
    internal::read_ply(path, in, size, points, comments);
    declared = points.size();
  } else if (format == Format::las) {
    try {
      // The header travels in the comments, for a LAS output (and as a comment of a PLY one).
      comments = las_file::to_comment(las_file::read(file, in, size, points)) + '\n';
    } catch (const las_file::Error& e) {
      throw Error(e.what());
    }
  } else {
    declared = format == Format::xyz ? internal::scan_xyz(path, in) : internal::scan_off(path, in);
    if (declared == 0) throw Error(file + " holds no points (only blank or comment lines)");
    in.clear();
    in.seekg(0);
    const bool ok = format == Format::xyz ? CGAL::IO::read_XYZ(in, points) : CGAL::IO::read_OFF(in, points);
    if (!ok || points.size() != declared)
      throw Error(file + ": CGAL read " + std::to_string(points.size()) + " of its " + std::to_string(declared) +
                  " points; the file is damaged or was changed while being read");
  }
  std::size_t i = 1;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    const Kernel::Point_3& p = points.point(*it);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw Error(file + ": vertex " + std::to_string(i) + " (counting from 1) has a non-finite coordinate (" +
                  std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                  "); every coordinate must be a finite number");
  }
}

// Removes the property `name` if the point set has one of a PLY scalar type.
inline void remove_property(Point_set& points, const std::string& name)
{
  while (internal::visit_ply_property(points, name, [&](auto& map) { points.remove_property_map(map); })) {
  }
}

// The properties that a format cannot hold (XYZ and OFF keep the points and their normals; LAS
// the points and the fields of its point formats, not the normals).
inline std::vector<std::string> properties_lost(const Point_set& points, Format format)
{
  static const std::set<std::string> las_fields = {
      "point", "intensity", "return_number", "number_of_returns", "scan_direction_flag", "edge_of_flight_line",
      "classification", "synthetic_flag", "key_point_flag", "withheld_flag", "overlap_flag", "scanner_channel",
      "user_data", "point_source_id", "scan_angle_rank", "scan_angle", "gps_time", "red", "green", "blue", "nir"};
  std::vector<std::string> lost;
  if (format == Format::ply) return lost;
  for (const std::string& name : points.properties())
    if (format == Format::las ? las_fields.count(name) == 0 : name != "point" && name != "normal")
      lost.push_back(name);
  return lost;
}

// Writes `points` in `format` to `os` (opened in binary mode), coordinates to 17 digits in text.
// LAS: with the LAS header found in `comments` (a LAS input's version, format, scale and offset),
// else LAS 1.2 format 3, a scale of 0.001 and the offset at the bounding box's minimum; a
// coordinate or value that does not fit its LAS field is an Error.
inline bool write(std::ostream& os, Format format, const Point_set& points, const std::string& comments)
{
  const auto precision = CGAL::parameters::stream_precision(17);
  switch (format) {
    case Format::las: {
      las_file::Header h;
      if (!las_file::from_comments(comments, h)) h = las_file::default_header(points);
      try {
        return las_file::write("LAS output", os, points, h);
      } catch (const las_file::Error& e) {
        throw Error(e.what());
      }
    }
    case Format::ply:
      CGAL::IO::set_mode(os, CGAL::IO::BINARY);
      return CGAL::IO::write_PLY(os, points, comments, precision);
    case Format::off:
      return CGAL::IO::write_OFF(os, points, precision);
    case Format::xyz: {
      // As a range of indices, not as a Point_set_3: see the top of this file.
      const auto range = CGAL::make_range(points.begin(), points.end());
      if (points.has_normal_map())
        return CGAL::IO::write_XYZ(os, range, precision.point_map(points.point_map()).normal_map(points.normal_map()));
      return CGAL::IO::write_XYZ(os, range, precision.point_map(points.point_map()));
    }
  }
  return false;
}

}  // namespace point_set_file

#endif  // INTRINSIC_SIMPLIFY_POINT_SET_FILE_H

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command-line tool's LAS files (ASPRS LAS 1.2, 1.3 and 1.4, point data formats 0 to 10,
// uncompressed), read into a CGAL Point_set_3 and written back. Debian packages no LAS library
// (no PDAL, LASlib or LASzip), and CGAL's own LAS reader needs LASlib: this is a small reader and
// writer of the public specification.
//
// Read: the points as doubles (X * scale + offset), and as properties intensity, return_number,
// number_of_returns, scan_direction_flag, edge_of_flight_line, classification, synthetic_flag,
// key_point_flag, withheld_flag, user_data, point_source_id, and by format scan_angle_rank
// (formats 0-5, degrees) or scan_angle (6-10, units of 0.006 degree), overlap_flag and
// scanner_channel (6-10), gps_time, red / green / blue, nir. Not kept: the VLRs and EVLRs (the
// coordinate reference system among them; the point data offset is honoured), the extra bytes
// past a format's record (skipped, whatever an extra bytes VLR says of them), the waveform
// packets (formats 4, 5, 9, 10: written as descriptor 0, "no waveform").
// Written: the version, format, global encoding (without its waveform bits), scale and offset of
// the LAS header given (the input's), the fields from the properties of those names in any number
// type (absent: 0; return_number and number_of_returns 1; an 8-bit colour, as PLY has, scaled by
// 257 to LAS's 16 bits), every coordinate and value checked to fit its field. LAZ is refused.
// Every refusal is an Error whose message says what is wrong and what to do.
#ifndef INTRINSIC_SIMPLIFY_LAS_FILE_H
#define INTRINSIC_SIMPLIFY_LAS_FILE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace las_file {

struct Error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

inline const char* laz_message() { return "LAZ (compressed LAS) is not supported: decompress it with laszip first"; }

// What a LAS output takes over from its input's header.
struct Header
{
  int minor = 2;   // LAS 1.minor
  int format = 3;  // point data format
  std::uint16_t global_encoding = 0;
  double scale[3] = {0.001, 0.001, 0.001};
  double offset[3] = {0, 0, 0};
};

// The header as one PLY comment line, so that it travels with the point set's comments (a LAS
// read, then written as PLY and back as LAS, keeps its scale and offset); 17 digits are exact.
inline const char* comment_prefix() { return "intrinsic_simplify LAS header:"; }

inline std::string to_comment(const Header& h)
{
  std::ostringstream s;
  s.precision(17);
  s << comment_prefix() << " version 1." << h.minor << " format " << h.format << " global_encoding "
    << h.global_encoding << " scale " << h.scale[0] << ' ' << h.scale[1] << ' ' << h.scale[2] << " offset "
    << h.offset[0] << ' ' << h.offset[1] << ' ' << h.offset[2];
  return s.str();
}

// The header of the last such line in `comments`, if any (false otherwise, or when it is damaged).
inline bool from_comments(const std::string& comments, Header& out)
{
  std::istringstream lines(comments);
  bool found = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(comment_prefix(), 0) != 0) continue;
    std::istringstream s(line.substr(std::strlen(comment_prefix())));
    Header h;
    std::string version, w1, w2, w3, w4;
    char dot = 0;
    int major = 0;
    s >> version >> major >> dot >> h.minor >> w1 >> h.format >> w2 >> h.global_encoding >> w3 >> h.scale[0] >>
        h.scale[1] >> h.scale[2] >> w4 >> h.offset[0] >> h.offset[1] >> h.offset[2];
    const bool finite = std::isfinite(h.scale[0] * h.scale[1] * h.scale[2]) &&
                        std::isfinite(h.offset[0] + h.offset[1] + h.offset[2]);
    if (s && version == "version" && major == 1 && dot == '.' && h.minor >= 2 && h.minor <= 4 && w1 == "format" &&
        h.format >= 0 && h.format <= (h.minor == 4 ? 10 : h.minor == 3 ? 5 : 3) && w2 == "global_encoding" &&
        w3 == "scale" && w4 == "offset" && finite && h.scale[0] != 0 && h.scale[1] != 0 && h.scale[2] != 0) {
      out = h;
      found = true;
    }
  }
  return found;
}

namespace internal {

// The point record of a format: its size and what it holds (ASPRS LAS 1.4 R15, section 2.6).
struct Layout
{
  std::size_t size;
  bool extended;  // formats 6-10: 4-bit returns, 8-bit classes, 16-bit scan angle, gps_time always
  bool gps;
  std::size_t rgb;  // offset of red, green, blue; 0: none
  std::size_t nir;  // offset of nir; 0: none
  std::size_t wave; // offset of the 29-byte wave packet; 0: none
};

inline Layout layout(int format)
{
  static const Layout table[] = {{20, false, false, 0, 0, 0},  {28, false, true, 0, 0, 0},
                                 {26, false, false, 20, 0, 0}, {34, false, true, 28, 0, 0},
                                 {57, false, true, 0, 0, 28},  {63, false, true, 28, 0, 34},
                                 {30, true, true, 0, 0, 0},    {36, true, true, 30, 0, 0},
                                 {38, true, true, 30, 36, 0},  {59, true, true, 0, 0, 30},
                                 {67, true, true, 30, 36, 38}};
  return table[format];
}

// The lowest version that has a format.
inline int minimum_minor(int format) { return format <= 3 ? 2 : format <= 5 ? 3 : 4; }

// The header's size by version (1.2: 227 bytes; 1.3 adds the waveform start; 1.4 the EVLRs and
// the 64-bit counts).
inline std::size_t header_size(int minor) { return minor == 2 ? 227 : minor == 3 ? 235 : 375; }

// Little-endian, whatever the machine.
template <typename T>
T get(const unsigned char* p)
{
  typedef std::conditional_t<sizeof(T) == 1, std::uint8_t,
                             std::conditional_t<sizeof(T) == 2, std::uint16_t,
                                                std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> > >
      U;
  U u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u = U(u | (U(p[i]) << (8 * i)));
  T t;
  std::memcpy(&t, &u, sizeof(T));
  return t;
}

template <typename T>
void put(unsigned char* p, T t)
{
  typedef std::conditional_t<sizeof(T) == 1, std::uint8_t,
                             std::conditional_t<sizeof(T) == 2, std::uint16_t,
                                                std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> > >
      U;
  U u;
  std::memcpy(&u, &t, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) p[i] = static_cast<unsigned char>(u >> (8 * i));
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The property maps a LAS point fills, by name and type.
template <typename PointSet>
struct Maps
{
  template <typename T>
  using Map = typename PointSet::template Property_map<T>;
  Map<std::uint16_t> intensity, point_source_id, red, green, blue, nir;
  Map<std::uint8_t> return_number, number_of_returns, scan_direction_flag, edge_of_flight_line, classification,
      synthetic_flag, key_point_flag, withheld_flag, overlap_flag, scanner_channel, user_data;
  Map<std::int8_t> scan_angle_rank;
  Map<std::int16_t> scan_angle;
  Map<double> gps_time;

  template <typename T>
  static Map<T> add(PointSet& points, const std::string& name)
  {
    auto added = points.template add_property_map<T>(name, T());
    if (!added.second) throw std::logic_error("las_file: the point set already has a property " + quoted(name));
    return added.first;
  }

  Maps(PointSet& points, const Layout& l)
  {
    intensity = add<std::uint16_t>(points, "intensity");
    return_number = add<std::uint8_t>(points, "return_number");
    number_of_returns = add<std::uint8_t>(points, "number_of_returns");
    scan_direction_flag = add<std::uint8_t>(points, "scan_direction_flag");
    edge_of_flight_line = add<std::uint8_t>(points, "edge_of_flight_line");
    classification = add<std::uint8_t>(points, "classification");
    synthetic_flag = add<std::uint8_t>(points, "synthetic_flag");
    key_point_flag = add<std::uint8_t>(points, "key_point_flag");
    withheld_flag = add<std::uint8_t>(points, "withheld_flag");
    user_data = add<std::uint8_t>(points, "user_data");
    point_source_id = add<std::uint16_t>(points, "point_source_id");
    if (l.extended) {
      overlap_flag = add<std::uint8_t>(points, "overlap_flag");
      scanner_channel = add<std::uint8_t>(points, "scanner_channel");
      scan_angle = add<std::int16_t>(points, "scan_angle");
    } else {
      scan_angle_rank = add<std::int8_t>(points, "scan_angle_rank");
    }
    if (l.gps) gps_time = add<double>(points, "gps_time");
    if (l.rgb) {
      red = add<std::uint16_t>(points, "red");
      green = add<std::uint16_t>(points, "green");
      blue = add<std::uint16_t>(points, "blue");
    }
    if (l.nir) nir = add<std::uint16_t>(points, "nir");
  }
};

}  // namespace internal

// Reads a LAS file of `file_size` bytes from `in` (opened in binary, at its start) into `points`,
// which must be empty, and returns its header. `name` names the file in the messages ("input
// 'a.las'"). Every count is checked against the file size before anything is allocated for it.
template <typename PointSet>
Header read(const std::string& name, std::istream& in, std::uintmax_t file_size, PointSet& points)
{
  using namespace internal;
  typedef typename PointSet::Point_3 Point;
  const std::string at = name + ": ";
  unsigned char h[375] = {};
  const std::size_t probe = std::size_t(std::min<std::uintmax_t>(file_size, sizeof h));
  in.read(reinterpret_cast<char*>(h), std::streamsize(probe));
  if (std::size_t(in.gcount()) != probe) throw Error(at + "cannot read the LAS header");
  if (probe < 4 || std::memcmp(h, "LASF", 4) != 0)
    throw Error(at + "not a LAS file (it does not start with the signature 'LASF')");
  if (probe < 227)
    throw Error(at + "truncated: " + std::to_string(file_size) + " bytes, fewer than a LAS header's 227");
  const int major = h[24], minor = h[25];
  if (major != 1 || minor < 2 || minor > 4)
    throw Error(at + "LAS version " + std::to_string(major) + "." + std::to_string(minor) +
                " is not supported (LAS 1.2, 1.3 and 1.4 are); convert it with a LAS tool first");
  const std::uint16_t header_bytes = get<std::uint16_t>(h + 94);
  const std::uint32_t data_offset = get<std::uint32_t>(h + 96), number_of_vlrs = get<std::uint32_t>(h + 100);
  const std::uint8_t format_byte = h[104];
  const std::uint16_t record_length = get<std::uint16_t>(h + 105);
  if (header_bytes < header_size(minor))
    throw Error(at + "the header size is " + std::to_string(header_bytes) + " bytes; LAS 1." + std::to_string(minor) +
                " needs at least " + std::to_string(header_size(minor)) + "; the header is damaged");
  if (header_bytes > file_size || probe < header_size(minor))
    throw Error(at + "truncated: the header of " + std::to_string(header_bytes) + " bytes is longer than the file (" +
                std::to_string(file_size) + " bytes)");
  if (format_byte & 0xC0) throw Error(at + laz_message() + " (the point data format has the compression bits set)");
  const int format = format_byte;
  if (format > 10)
    throw Error(at + "unknown point data format " + std::to_string(format) + "; LAS formats are 0 to 10");
  if (minimum_minor(format) > minor)
    throw Error(at + "point data format " + std::to_string(format) + " needs LAS 1." +
                std::to_string(minimum_minor(format)) + ", the header says 1." + std::to_string(minor) +
                "; the header is damaged");
  const Layout l = layout(format);
  if (record_length < l.size)
    throw Error(at + "the point record length is " + std::to_string(record_length) + " bytes, but format " +
                std::to_string(format) + " needs at least " + std::to_string(l.size) + "; the header is damaged");
  if (data_offset < header_bytes || data_offset > file_size)
    throw Error(at + "the point data offset " + std::to_string(data_offset) + " lies " +
                (data_offset < header_bytes ? "within the header (" + std::to_string(header_bytes) + " bytes)"
                                            : "beyond the file (" + std::to_string(file_size) + " bytes)") +
                "; the header is damaged or the file truncated");

  // The VLRs lie between the header and the point data: walked for the LAZ one (a LAS file
  // renamed from .laz), each checked to end before the points.
  std::uint64_t position = header_bytes;
  for (std::uint32_t i = 0; i < number_of_vlrs; ++i) {
    unsigned char v[54];
    if (position + 54 > data_offset)
      throw Error(at + "variable length record " + std::to_string(i + 1) + " of " + std::to_string(number_of_vlrs) +
                  " would run past the point data offset " + std::to_string(data_offset) +
                  "; the header's VLR count or offset is wrong");
    in.seekg(std::streamoff(position));
    in.read(reinterpret_cast<char*>(v), 54);
    if (!in) throw Error(at + "cannot read variable length record " + std::to_string(i + 1));
    const std::string user(reinterpret_cast<const char*>(v + 2), strnlen(reinterpret_cast<const char*>(v + 2), 16));
    if (user == "laszip encoded" && get<std::uint16_t>(v + 18) == 22204)
      throw Error(at + laz_message() + " (it has the laszip VLR)");
    position += 54 + get<std::uint16_t>(v + 20);
    if (position > data_offset)
      throw Error(at + "variable length record " + std::to_string(i + 1) + " of " + std::to_string(number_of_vlrs) +
                  " runs past the point data offset " + std::to_string(data_offset) +
                  "; the header's VLR count or offset is wrong");
  }

  // The count: 1.4 has a 64-bit one besides the legacy 32-bit one (0 for formats 6-10, and for
  // more than 2^32 - 1 points).
  const std::uint64_t legacy = get<std::uint32_t>(h + 107);
  std::uint64_t count = legacy;
  if (minor == 4) {
    const std::uint64_t extended = get<std::uint64_t>(h + 247);
    if (extended != 0 && legacy != 0 && extended != legacy)
      throw Error(at + "the header's point counts disagree (legacy " + std::to_string(legacy) + ", LAS 1.4 " +
                  std::to_string(extended) + "); the header is damaged");
    if (extended != 0) count = extended;
  }
  if (count == 0) throw Error(at + "the LAS header declares 0 points; the file holds no points");
  const std::uintmax_t data = file_size - data_offset;
  if (count > data / record_length)
    throw Error(at + "the LAS header declares " + std::to_string(count) + " points of " +
                std::to_string(record_length) + " bytes each, but the " + std::to_string(data) +
                " bytes after the point data offset can hold at most " + std::to_string(data / record_length) +
                "; the file is truncated or its point count is wrong");
  // Bytes after the points are waveform data (1.3, 1.4) or EVLRs (1.4), which the header points
  // at; anything else means that the count does not describe the file.
  const std::uintmax_t end = data_offset + count * record_length;
  if (end < file_size) {
    const std::uint64_t waveform = minor >= 3 ? get<std::uint64_t>(h + 227) : 0;
    const std::uint64_t evlr = minor == 4 ? get<std::uint64_t>(h + 235) : 0;
    const std::uint32_t evlrs = minor == 4 ? get<std::uint32_t>(h + 243) : 0;
    const bool described = (waveform >= end && waveform < file_size) || (evlrs > 0 && evlr >= end && evlr < file_size);
    if (!described)
      throw Error(at + std::to_string(file_size - end) + " bytes after the " + std::to_string(count) +
                  " declared points, which no waveform or EVLR start in the header accounts for; "
                  "the header's point count does not match the file");
  }

  Header out;
  out.minor = minor;
  out.format = format;
  out.global_encoding = get<std::uint16_t>(h + 6);
  for (int c = 0; c < 3; ++c) {
    out.scale[c] = get<double>(h + 131 + 8 * c);
    out.offset[c] = get<double>(h + 155 + 8 * c);
    const char* axis[] = {"x", "y", "z"};
    if (!std::isfinite(out.scale[c]) || out.scale[c] == 0)
      throw Error(at + "the " + axis[c] + " scale factor is " + std::to_string(out.scale[c]) +
                  "; it must be a finite number other than 0");
    if (!std::isfinite(out.offset[c]))
      throw Error(at + "the " + axis[c] + " offset is not finite; the header is damaged");
  }

  // The records, a block at a time; the count is bounded by the file size, so reserving is safe.
  points.reserve(std::size_t(count));
  Maps<PointSet> m(points, l);
  in.clear();
  in.seekg(std::streamoff(data_offset));
  const std::size_t block = std::max<std::size_t>(1, (std::size_t(1) << 22) / record_length);
  std::vector<unsigned char> buffer(std::size_t(std::min<std::uint64_t>(count, block)) * record_length);
  for (std::uint64_t first = 0; first < count; first += block) {
    const std::size_t n = std::size_t(std::min<std::uint64_t>(block, count - first));
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(n * record_length));
    if (std::size_t(in.gcount()) != n * record_length)
      throw Error(at + "cannot read point " + std::to_string(first + std::size_t(in.gcount()) / record_length + 1) +
                  " of " + std::to_string(count) + "; the file was changed while being read");
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned char* r = buffer.data() + k * record_length;
      double xyz[3];
      for (int c = 0; c < 3; ++c) xyz[c] = get<std::int32_t>(r + 4 * c) * out.scale[c] + out.offset[c];
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
        throw Error(at + "point " + std::to_string(first + k + 1) + " (counting from 1) is not finite at the "
                    "header's scale and offset; the header is damaged");
      const auto i = *points.insert(Point(xyz[0], xyz[1], xyz[2]));
      m.intensity[i] = get<std::uint16_t>(r + 12);
      const unsigned char b14 = r[14], b15 = r[15];
      if (l.extended) {
        m.return_number[i] = b14 & 15;
        m.number_of_returns[i] = b14 >> 4;
        m.synthetic_flag[i] = b15 & 1;
        m.key_point_flag[i] = (b15 >> 1) & 1;
        m.withheld_flag[i] = (b15 >> 2) & 1;
        m.overlap_flag[i] = (b15 >> 3) & 1;
        m.scanner_channel[i] = (b15 >> 4) & 3;
        m.scan_direction_flag[i] = (b15 >> 6) & 1;
        m.edge_of_flight_line[i] = b15 >> 7;
        m.classification[i] = r[16];
        m.user_data[i] = r[17];
        m.scan_angle[i] = get<std::int16_t>(r + 18);
        m.point_source_id[i] = get<std::uint16_t>(r + 20);
      } else {
        m.return_number[i] = b14 & 7;
        m.number_of_returns[i] = (b14 >> 3) & 7;
        m.scan_direction_flag[i] = (b14 >> 6) & 1;
        m.edge_of_flight_line[i] = b14 >> 7;
        m.classification[i] = b15 & 31;
        m.synthetic_flag[i] = (b15 >> 5) & 1;
        m.key_point_flag[i] = (b15 >> 6) & 1;
        m.withheld_flag[i] = b15 >> 7;
        m.scan_angle_rank[i] = get<std::int8_t>(r + 16);
        m.user_data[i] = r[17];
        m.point_source_id[i] = get<std::uint16_t>(r + 18);
      }
      if (l.gps) m.gps_time[i] = get<double>(r + (l.extended ? 22 : 20));
      if (l.rgb) {
        m.red[i] = get<std::uint16_t>(r + l.rgb);
        m.green[i] = get<std::uint16_t>(r + l.rgb + 2);
        m.blue[i] = get<std::uint16_t>(r + l.rgb + 4);
      }
      if (l.nir) m.nir[i] = get<std::uint16_t>(r + l.nir);
    }
  }
  return out;
}

namespace internal {

// The values of a number property (any of the PLY scalar types) as doubles in point order, or
// nothing; `bytes` gets the size of its type (1: an 8-bit colour, scaled to 16 bits).
template <typename T, typename PointSet>
bool values_as(const PointSet& points, const std::string& name, std::vector<double>& out, std::size_t& bytes)
{
  auto found = points.template property_map<T>(name);
  if (!found.second) return false;
  out.clear();
  out.reserve(points.size());
  for (auto it = points.begin(); it != points.end(); ++it) out.push_back(double(found.first[*it]));
  bytes = sizeof(T);
  return true;
}

template <typename PointSet>
bool values(const PointSet& points, const std::string& name, std::vector<double>& out, std::size_t& bytes)
{
  return values_as<std::int8_t>(points, name, out, bytes) || values_as<std::uint8_t>(points, name, out, bytes) ||
         values_as<std::int16_t>(points, name, out, bytes) || values_as<std::uint16_t>(points, name, out, bytes) ||
         values_as<std::int32_t>(points, name, out, bytes) || values_as<std::uint32_t>(points, name, out, bytes) ||
         values_as<float>(points, name, out, bytes) || values_as<double>(points, name, out, bytes);
}

// One integer field of the output: its property's values, or `absent` for every point; each
// value rounded and checked against [low, high].
struct Field
{
  std::string name;
  std::vector<double> v;
  double absent = 0, low = 0, high = 0, factor = 1;

  template <typename PointSet>
  Field(const PointSet& points, const std::string& n, double lo, double hi, double a = 0, bool colour = false)
      : name(n), absent(a), low(lo), high(hi)
  {
    std::size_t bytes = 0;
    if (values(points, name, v, bytes) && colour && bytes == 1) factor = 257;  // 0..255 to 0..65535
  }

  long long operator()(std::size_t i, const std::string& at) const
  {
    if (v.empty()) return static_cast<long long>(absent);
    const double x = std::nearbyint(v[i] * factor);
    if (!(x >= low && x <= high)) {
      std::ostringstream s;
      s.precision(17);
      s << at << "property " << quoted(name) << " of point " << i + 1 << " (counting from 1) is " << v[i]
        << ", outside the LAS field's range " << low << " to " << high << "; fix the value or remove the property";
      throw Error(s.str());
    }
    return static_cast<long long>(x);
  }
};

}  // namespace internal

// The header of a LAS output for a point set that does not come from a LAS file: LAS 1.2, format 3
// (gps_time and colour), a scale of 0.001 and the offset at the bounding box's minimum.
template <typename PointSet>
Header default_header(const PointSet& points)
{
  Header h;
  for (int c = 0; c < 3; ++c) h.offset[c] = std::numeric_limits<double>::infinity();
  for (auto it = points.begin(); it != points.end(); ++it)
    for (int c = 0; c < 3; ++c) h.offset[c] = std::min(h.offset[c], double(points.point(*it)[c]));
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(h.offset[c])) h.offset[c] = 0;
  return h;
}

// Writes `points` as LAS with the version, format, global encoding, scale and offset of `h` to
// `os` (opened in binary). Every coordinate must fit LAS's 32-bit integers at that scale and
// offset, every property value its field: otherwise an Error names the point; `name` names the
// file ("output 'a.las'"). Returns whether the stream took every byte.
template <typename PointSet>
bool write(const std::string& name, std::ostream& os, const PointSet& points, const Header& h)
{
  using namespace internal;
  const std::string at = name + ": ";
  if (h.minor < 2 || h.minor > 4 || h.format < 0 || h.format > 10 || minimum_minor(h.format) > h.minor)
    throw Error(at + "no LAS 1." + std::to_string(h.minor) + " point data format " + std::to_string(h.format));
  const Layout l = layout(h.format);
  const std::uint64_t count = points.size();
  if (count == 0) throw Error(at + "no points to write");
  if (!l.extended && count > 0xFFFFFFFFu)
    throw Error(at + std::to_string(count) + " points: more than LAS point data format " + std::to_string(h.format) +
                " can count (2^32 - 1)");

  const double returns_max = l.extended ? 15 : 7, class_max = l.extended ? 255 : 31;
  const Field intensity(points, "intensity", 0, 65535), return_number(points, "return_number", 0, returns_max, 1),
      number_of_returns(points, "number_of_returns", 0, returns_max, 1),
      scan_direction(points, "scan_direction_flag", 0, 1), edge(points, "edge_of_flight_line", 0, 1),
      classification(points, "classification", 0, class_max), synthetic(points, "synthetic_flag", 0, 1),
      key_point(points, "key_point_flag", 0, 1), withheld(points, "withheld_flag", 0, 1),
      overlap(points, "overlap_flag", 0, 1), channel(points, "scanner_channel", 0, 3),
      user_data(points, "user_data", 0, 255), source(points, "point_source_id", 0, 65535),
      angle_rank(points, "scan_angle_rank", -128, 127), angle(points, "scan_angle", -30000, 30000),
      red(points, "red", 0, 65535, 0, true), green(points, "green", 0, 65535, 0, true),
      blue(points, "blue", 0, 65535, 0, true), nir(points, "nir", 0, 65535, 0, true);
  std::vector<double> gps;
  std::size_t bytes = 0;
  if (l.gps) values(points, "gps_time", gps, bytes);

  // The records, with the header's bounds (of the quantized coordinates) and counts by return.
  std::vector<unsigned char> records(std::size_t(count) * l.size, 0);
  double low[3], high[3];
  for (int c = 0; c < 3; ++c) low[c] = std::numeric_limits<double>::infinity(), high[c] = -low[c];
  std::uint64_t by_return[15] = {};
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    unsigned char* r = records.data() + i * l.size;
    for (int c = 0; c < 3; ++c) {
      const double p = double(points.point(*it)[c]);
      const double q = std::nearbyint((p - h.offset[c]) / h.scale[c]);
      if (!(q >= -2147483648.0 && q <= 2147483647.0)) {
        std::ostringstream s;
        s.precision(17);
        const char* axis[] = {"x", "y", "z"};
        s << at << "point " << i + 1 << " (counting from 1) has " << axis[c] << " = " << p
          << ", which LAS's 32-bit integers cannot hold at scale " << h.scale[c] << " and offset " << h.offset[c]
          << " (from " << h.offset[c] - 2147483648.0 * std::abs(h.scale[c]) << " to "
          << h.offset[c] + 2147483647.0 * std::abs(h.scale[c])
          << "); write .ply, or a LAS with a larger scale (a LAS input's scale and offset are kept)";
        throw Error(s.str());
      }
      put<std::int32_t>(r + 4 * c, std::int32_t(q));
      low[c] = std::min(low[c], q * h.scale[c] + h.offset[c]);
      high[c] = std::max(high[c], q * h.scale[c] + h.offset[c]);
    }
    put<std::uint16_t>(r + 12, std::uint16_t(intensity(i, at)));
    const long long rn = return_number(i, at), nr = number_of_returns(i, at);
    if (rn >= 1 && rn <= (l.extended ? 15 : 5)) ++by_return[rn - 1];
    if (l.extended) {
      r[14] = static_cast<unsigned char>(rn | (nr << 4));
      r[15] = static_cast<unsigned char>(synthetic(i, at) | (key_point(i, at) << 1) | (withheld(i, at) << 2) |
                                         (overlap(i, at) << 3) | (channel(i, at) << 4) |
                                         (scan_direction(i, at) << 6) | (edge(i, at) << 7));
      r[16] = static_cast<unsigned char>(classification(i, at));
      r[17] = static_cast<unsigned char>(user_data(i, at));
      put<std::int16_t>(r + 18, std::int16_t(angle(i, at)));
      put<std::uint16_t>(r + 20, std::uint16_t(source(i, at)));
    } else {
      r[14] = static_cast<unsigned char>(rn | (nr << 3) | (scan_direction(i, at) << 6) | (edge(i, at) << 7));
      r[15] = static_cast<unsigned char>(classification(i, at) | (synthetic(i, at) << 5) | (key_point(i, at) << 6) |
                                         (withheld(i, at) << 7));
      put<std::int8_t>(r + 16, std::int8_t(angle_rank(i, at)));
      r[17] = static_cast<unsigned char>(user_data(i, at));
      put<std::uint16_t>(r + 18, std::uint16_t(source(i, at)));
    }
    if (l.gps) put<double>(r + (l.extended ? 22 : 20), gps.empty() ? 0.0 : gps[i]);
    if (l.rgb) {
      put<std::uint16_t>(r + l.rgb, std::uint16_t(red(i, at)));
      put<std::uint16_t>(r + l.rgb + 2, std::uint16_t(green(i, at)));
      put<std::uint16_t>(r + l.rgb + 4, std::uint16_t(blue(i, at)));
    }
    if (l.nir) put<std::uint16_t>(r + l.nir, std::uint16_t(nir(i, at)));
    // The wave packet stays 0: descriptor 0 is "no waveform data" (the waveforms are not copied).
  }

  const std::size_t header_bytes = header_size(h.minor);
  std::vector<unsigned char> head(header_bytes, 0);
  std::memcpy(head.data(), "LASF", 4);
  // Without the waveform bits (1, 2): the waveforms are not copied.
  put<std::uint16_t>(&head[6], std::uint16_t(h.global_encoding & ~6u));
  head[24] = 1;
  head[25] = static_cast<unsigned char>(h.minor);
  const char software[] = "intrinsic_simplify";
  std::memcpy(&head[58], software, sizeof software - 1);
  put<std::uint16_t>(&head[94], std::uint16_t(header_bytes));
  put<std::uint32_t>(&head[96], std::uint32_t(header_bytes));
  head[104] = static_cast<unsigned char>(h.format);
  put<std::uint16_t>(&head[105], std::uint16_t(l.size));
  // Legacy counts: 0 for formats 6-10 (LAS 1.4 R15), which count in the 64-bit fields only.
  if (!l.extended) {
    put<std::uint32_t>(&head[107], std::uint32_t(count));
    for (int k = 0; k < 5; ++k) put<std::uint32_t>(&head[111 + 4 * k], std::uint32_t(by_return[k]));
  }
  for (int c = 0; c < 3; ++c) {
    put<double>(&head[131 + 8 * c], h.scale[c]);
    put<double>(&head[155 + 8 * c], h.offset[c]);
    put<double>(&head[179 + 16 * c], high[c]);
    put<double>(&head[187 + 16 * c], low[c]);
  }
  if (h.minor == 4) {
    put<std::uint64_t>(&head[247], count);
    for (int k = 0; k < 15; ++k) put<std::uint64_t>(&head[255 + 8 * k], by_return[k]);
  }
  os.write(reinterpret_cast<const char*>(head.data()), std::streamsize(head.size()));
  os.write(reinterpret_cast<const char*>(records.data()), std::streamsize(records.size()));
  return bool(os);
}

}  // namespace las_file

#endif  // INTRINSIC_SIMPLIFY_LAS_FILE_H

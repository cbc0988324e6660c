// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tool's LAS reader and writer (src/las_file.h, through src/point_set_file.h): every point
// data format 0-10 written and read back equal; the bytes where the ASPRS specification puts them
// (so that reader and writer cannot agree on a wrong layout); the LAS files of CGAL's examples and
// demo (written by other programs) read with their headers' counts and bounds; CGAL's building scan
// converted and read back; the refusals of the writer. (Bad LAS files given to the tool:
// test/bad_input/bad_input.py.)

#define BOOST_TEST_MODULE las
#include <boost/test/included/unit_test.hpp>

#include "../src/point_set_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace PSF = point_set_file;
typedef PSF::Point_set Point_set;
typedef PSF::Kernel::Point_3 Point;

namespace {

const std::string work_dir = "test_las_files";

std::string path_of(const std::string& name)
{
  std::filesystem::create_directories(work_dir);
  return work_dir + "/" + name;
}

// The fields of each format, by name, and a value of each for point i that spans its range.
struct Field
{
  const char* name;
  bool legacy, extended;  // in formats 0-5, in 6-10
  int kind;               // 0: always, 1: gps, 2: rgb, 3: nir
};

const Field fields[] = {{"intensity", true, true, 0},       {"return_number", true, true, 0},
                        {"number_of_returns", true, true, 0}, {"scan_direction_flag", true, true, 0},
                        {"edge_of_flight_line", true, true, 0}, {"classification", true, true, 0},
                        {"synthetic_flag", true, true, 0},  {"key_point_flag", true, true, 0},
                        {"withheld_flag", true, true, 0},   {"overlap_flag", false, true, 0},
                        {"scanner_channel", false, true, 0}, {"user_data", true, true, 0},
                        {"point_source_id", true, true, 0}, {"scan_angle_rank", true, false, 0},
                        {"scan_angle", false, true, 0},     {"gps_time", true, true, 1},
                        {"red", true, true, 2},             {"green", true, true, 2},
                        {"blue", true, true, 2},            {"nir", true, true, 3}};

bool has_gps(int f) { return f == 1 || f >= 3; }
bool has_rgb(int f) { return f == 2 || f == 3 || f == 5 || f == 7 || f == 8 || f == 10; }
bool has_nir(int f) { return f == 8 || f == 10; }

bool in_format(const Field& field, int f)
{
  const bool extended = f >= 6;
  if (extended ? !field.extended : !field.legacy) return false;
  return field.kind == 0 || (field.kind == 1 && has_gps(f)) || (field.kind == 2 && has_rgb(f)) ||
         (field.kind == 3 && has_nir(f));
}

// The value of a field for point i in format f: the extremes of each range among them.
double value(const std::string& name, std::size_t i, int f)
{
  const bool ext = f >= 6;
  if (name == "intensity") return double((i * 7919) % 65536);
  if (name == "return_number") return double(i % (ext ? 16 : 8));
  if (name == "number_of_returns") return double((i * 3) % (ext ? 16 : 8));
  if (name == "classification") return double((i * 5) % (ext ? 256 : 32));
  if (name == "scanner_channel") return double(i % 4);
  if (name == "user_data") return double((i * 11) % 256);
  if (name == "point_source_id") return double((i * 4099) % 65536);
  if (name == "scan_angle_rank") return double(int(i % 181) - 90);
  if (name == "scan_angle") return double(int((i * 997) % 60001) - 30000);
  if (name == "gps_time") return 123456.789 + 0.000001 * double(i) * double(i);
  if (name == "red" || name == "green" || name == "blue" || name == "nir")
    return double((i * 6151 + name.size()) % 65536);
  return double((i + name.size()) % 2);  // the flags
}

template <typename T>
void add(Point_set& points, const std::string& name, int f)
{
  auto map = points.add_property_map<T>(name, T()).first;
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) map[*it] = T(value(name, i, f));
}

// n points on integer multiples of the scale from the offset (exact in LAS), with every field of
// format f; the coordinates reach the 32-bit limits.
Point_set make_points(std::size_t n, int f, const las_file::Header& h)
{
  Point_set points;
  for (std::size_t i = 0; i < n; ++i) {
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const std::int64_t q = i == 0 ? -2147483648LL : i == 1 ? 2147483647LL : std::int64_t(i * 1000003 * (k + 1)) - 500000000;
      c[k] = double(q) * h.scale[k] + h.offset[k];
    }
    points.insert(Point(c[0], c[1], c[2]));
  }
  for (const Field& field : fields) {
    if (!in_format(field, f)) continue;
    const std::string name = field.name;
    if (name == "gps_time") add<double>(points, name, f);
    else if (name == "scan_angle_rank") add<std::int8_t>(points, name, f);
    else if (name == "scan_angle") add<std::int16_t>(points, name, f);
    else if (name == "intensity" || name == "point_source_id" || field.kind >= 2) add<std::uint16_t>(points, name, f);
    else add<std::uint8_t>(points, name, f);
  }
  return points;
}

// The values of a property in any type, as doubles, or empty when there is none.
std::vector<double> values(const Point_set& points, const std::string& name)
{
  std::vector<double> v;
  std::size_t bytes = 0;
  las_file::internal::values(points, name, v, bytes);
  return v;
}

std::string write_file(const std::string& name, const Point_set& points, const las_file::Header& h)
{
  const std::string path = path_of(name);
  std::ofstream out(path, std::ios::binary);
  BOOST_REQUIRE(las_file::write("output", out, points, h));
  return path;
}

std::vector<unsigned char> bytes_of(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

template <typename T>
T at(const std::vector<unsigned char>& b, std::size_t offset)
{
  BOOST_REQUIRE(offset + sizeof(T) <= b.size());
  return las_file::internal::get<T>(b.data() + offset);
}

}  // namespace

// Each format in its lowest version and in 1.4: points and every field equal after the round trip,
// the fields of other formats absent, the header's version, format, scale and offset kept.
BOOST_AUTO_TEST_CASE(round_trip_every_format)
{
  for (int f = 0; f <= 10; ++f)
    for (int minor : {las_file::internal::minimum_minor(f), 4}) {
      BOOST_TEST_CONTEXT("LAS 1." << minor << " format " << f)
      {
        las_file::Header h;
        h.minor = minor;
        h.format = f;
        h.global_encoding = 1;
        h.scale[0] = 0.01, h.scale[1] = 0.25, h.scale[2] = 0.001;
        h.offset[0] = 1000.5, h.offset[1] = -2000, h.offset[2] = 0;
        const Point_set points = make_points(300, f, h);
        const std::string path = write_file("format_" + std::to_string(f) + "_1" + std::to_string(minor) + ".las", points, h);
        Point_set back;
        std::string comments;
        PSF::read(path, back, comments);
        las_file::Header hb;
        BOOST_REQUIRE(las_file::from_comments(comments, hb));
        BOOST_TEST(hb.minor == minor);
        BOOST_TEST(hb.format == f);
        BOOST_TEST(hb.global_encoding == 1);
        for (int k = 0; k < 3; ++k) {
          BOOST_TEST(hb.scale[k] == h.scale[k]);
          BOOST_TEST(hb.offset[k] == h.offset[k]);
        }
        BOOST_REQUIRE(back.size() == points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
          BOOST_TEST(back.point(Point_set::Index(i)) == points.point(Point_set::Index(i)));
        for (const Field& field : fields) {
          const std::vector<double> got = values(back, field.name);
          if (!in_format(field, f)) {
            BOOST_TEST(got.empty(), field.name << " read from format " << f);
            continue;
          }
          BOOST_TEST_REQUIRE(got.size() == points.size(), field.name);
          std::size_t differ = 0;
          for (std::size_t i = 0; i < got.size(); ++i) differ += got[i] != value(field.name, i, f);
          BOOST_TEST(differ == 0u, field.name << ": " << differ << " values differ");
        }
      }
    }
}

// The bytes where LAS 1.4 R15 puts them (header table 3/4, point records tables 7-17).
BOOST_AUTO_TEST_CASE(bytes_as_the_specification_places_them)
{
  Point_set points;
  points.insert(Point(1.5, -2, 4));
  points.insert(Point(3, 5, -0.5));
  las_file::Header h = las_file::default_header(points);  // LAS 1.2 format 3, the offset at the minimum
  h.scale[0] = h.scale[1] = h.scale[2] = 0.5;
  auto intensity = points.add_property_map<std::uint16_t>("intensity", 0).first;
  auto rn = points.add_property_map<std::uint8_t>("return_number", 0).first;
  auto nr = points.add_property_map<std::uint8_t>("number_of_returns", 0).first;
  auto cls = points.add_property_map<std::uint8_t>("classification", 0).first;
  auto withheld = points.add_property_map<std::uint8_t>("withheld_flag", 0).first;
  auto gps = points.add_property_map<double>("gps_time", 0).first;
  auto red = points.add_property_map<std::uint8_t>("red", 0).first;  // 8 bits: scaled to 16
  const auto second = Point_set::Index(1);
  rn[Point_set::Index(0)] = 1;
  intensity[second] = 513;
  rn[second] = 2;
  nr[second] = 3;
  cls[second] = 6;
  withheld[second] = 1;
  gps[second] = 42.25;
  red[second] = 255;
  const std::vector<unsigned char> b = bytes_of(write_file("layout.las", points, h));
  BOOST_REQUIRE(b.size() == 227u + 2 * 34);
  BOOST_TEST(std::string(b.begin(), b.begin() + 4) == "LASF");
  BOOST_TEST(int(b[24]) == 1);
  BOOST_TEST(int(b[25]) == 2);
  BOOST_TEST(at<std::uint16_t>(b, 94) == 227);  // header size
  BOOST_TEST(at<std::uint32_t>(b, 96) == 227u); // offset to the points
  BOOST_TEST(int(b[104]) == 3);
  BOOST_TEST(at<std::uint16_t>(b, 105) == 34);
  BOOST_TEST(at<std::uint32_t>(b, 107) == 2u);
  BOOST_TEST(at<std::uint32_t>(b, 111) == 1u);  // points by return: one first ...
  BOOST_TEST(at<std::uint32_t>(b, 115) == 1u);  // ... and one second
  BOOST_TEST(at<double>(b, 131) == 0.5);
  BOOST_TEST(at<double>(b, 155) == 1.5);        // offsets: the minima
  BOOST_TEST(at<double>(b, 163) == -2.0);
  BOOST_TEST(at<double>(b, 171) == -0.5);
  BOOST_TEST(at<double>(b, 179) == 3.0);        // max x, min x, max y, min y, max z, min z
  BOOST_TEST(at<double>(b, 187) == 1.5);
  BOOST_TEST(at<double>(b, 195) == 5.0);
  BOOST_TEST(at<double>(b, 203) == -2.0);
  BOOST_TEST(at<double>(b, 211) == 4.0);
  BOOST_TEST(at<double>(b, 219) == -0.5);
  const std::size_t r = 227 + 34;  // the second point
  BOOST_TEST(at<std::int32_t>(b, r) == 3);      // (3 - 1.5) / 0.5
  BOOST_TEST(at<std::int32_t>(b, r + 4) == 14); // (5 + 2) / 0.5
  BOOST_TEST(at<std::int32_t>(b, r + 8) == 0);  // (-0.5 + 0.5) / 0.5
  BOOST_TEST(at<std::uint16_t>(b, r + 12) == 513);
  BOOST_TEST(int(b[r + 14]) == (2 | 3 << 3));
  BOOST_TEST(int(b[r + 15]) == (6 | 1 << 7));
  BOOST_TEST(at<double>(b, r + 20) == 42.25);
  BOOST_TEST(at<std::uint16_t>(b, r + 28) == 65535);
}

// CGAL's LAS files (examples and demo, written by other programs): the header's count read, every
// point within the header's bounds and each bound reached (to half the scale).
BOOST_AUTO_TEST_CASE(cgal_las_files)
{
#ifdef INTRINSIC_SIMPLIFICATION_LAS_DATA
  const std::string dir = INTRINSIC_SIMPLIFICATION_LAS_DATA;
  for (const char* name : {"examples/Point_set_processing_3/data/urban.las",
                           "examples/Point_set_processing_3/data/pig_points.las", "demo/Polyhedron/testing/data/oni.las"}) {
    BOOST_TEST_CONTEXT(name)
    {
      const std::string path = dir + "/" + name;
      const std::vector<unsigned char> b = bytes_of(path);
      BOOST_REQUIRE(b.size() > 227u);
      Point_set points;
      std::string comments;
      PSF::read(path, points, comments);
      BOOST_TEST(points.size() == at<std::uint32_t>(b, 107));
      BOOST_TEST(points.size() > 0u);
      for (int k = 0; k < 3; ++k) {
        const double scale = at<double>(b, 131 + 8 * k), high = at<double>(b, 179 + 16 * k),
                     low = at<double>(b, 187 + 16 * k);
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (auto it = points.begin(); it != points.end(); ++it) {
          lo = std::min(lo, points.point(*it)[k]);
          hi = std::max(hi, points.point(*it)[k]);
        }
        BOOST_TEST(std::abs(lo - low) <= scale / 2, "axis " << k << ": minimum " << lo << ", header " << low);
        BOOST_TEST(std::abs(hi - high) <= scale / 2, "axis " << k << ": maximum " << hi << ", header " << high);
      }
      // Written back with the same header, read again: the same points and fields.
      std::ostringstream out;
      BOOST_REQUIRE(PSF::write(out, PSF::Format::las, points, comments));
      const std::string copy = path_of("copy.las");
      std::ofstream(copy, std::ios::binary) << out.str();
      Point_set again;
      std::string again_comments;
      PSF::read(copy, again, again_comments);
      BOOST_TEST(again_comments == comments);
      BOOST_REQUIRE(again.size() == points.size());
      std::size_t differ = 0;
      for (std::size_t i = 0; i < points.size(); ++i)
        differ += again.point(Point_set::Index(i)) != points.point(Point_set::Index(i));
      for (const std::string& property : points.properties())
        if (property != "point") differ += values(again, property) != values(points, property);
      BOOST_TEST(differ == 0u);
    }
  }
#else
  BOOST_TEST_MESSAGE("CGAL's examples and demo tarballs not found: no LAS file of theirs to read");
#endif
}

// A LAS written as PLY (the tool's --help: its header kept in a comment) and that PLY written as
// LAS: the same version, format, scale and offset, so the same coordinates and fields.
BOOST_AUTO_TEST_CASE(las_through_ply_keeps_its_header)
{
  las_file::Header h;
  h.minor = 4;
  h.format = 8;
  h.scale[0] = 0.003, h.scale[1] = 0.007, h.scale[2] = 0.011;
  h.offset[0] = 5e5, h.offset[1] = 4e6, h.offset[2] = 100;
  const std::string las = write_file("through_ply.las", make_points(200, 8, h), h);
  Point_set points;
  std::string comments;
  PSF::read(las, points, comments);
  std::ostringstream ply_bytes;
  BOOST_REQUIRE(PSF::write(ply_bytes, PSF::Format::ply, points, comments));
  const std::string ply = path_of("through_ply.ply");
  std::ofstream(ply, std::ios::binary) << ply_bytes.str();
  Point_set from_ply;
  std::string ply_comments;
  PSF::read(ply, from_ply, ply_comments);
  std::ostringstream las_bytes;
  BOOST_REQUIRE(PSF::write(las_bytes, PSF::Format::las, from_ply, ply_comments));
  const std::vector<unsigned char> original = bytes_of(las);
  BOOST_TEST(las_bytes.str() == std::string(original.begin(), original.end()));
}

// CGAL's building scan (PLY, no LAS header): LAS 1.2 format 3 at scale 0.001 from the bounding
// box's minimum; every point back within half the scale, its colourless fields at their defaults.
BOOST_AUTO_TEST_CASE(building_scan_converted)
{
  Point_set points;
  std::string comments;
  PSF::read(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/points_3/building.ply", points, comments);
  BOOST_REQUIRE(points.size() == 100000u);
  std::ostringstream out;
  BOOST_REQUIRE(PSF::write(out, PSF::Format::las, points, comments));
  const std::string path = path_of("building.las");
  std::ofstream(path, std::ios::binary) << out.str();
  Point_set back;
  std::string back_comments;
  PSF::read(path, back, back_comments);
  las_file::Header h;
  BOOST_REQUIRE(las_file::from_comments(back_comments, h));
  BOOST_TEST(h.minor == 2);
  BOOST_TEST(h.format == 3);
  const las_file::Header expected = las_file::default_header(points);
  double worst = 0;
  for (int k = 0; k < 3; ++k) {
    BOOST_TEST(h.scale[k] == 0.001);
    BOOST_TEST(h.offset[k] == expected.offset[k]);
  }
  BOOST_REQUIRE(back.size() == points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(back.point(Point_set::Index(i))[k] - points.point(Point_set::Index(i))[k]));
  BOOST_TEST(worst <= 0.0005 * (1 + 1e-9));
  for (const char* one : {"return_number", "number_of_returns"})
    for (double v : values(back, one)) BOOST_TEST_REQUIRE(v == 1.0);
  for (double v : values(back, "intensity")) BOOST_TEST_REQUIRE(v == 0.0);
  // The PLY's own properties that LAS does not hold are named as lost.
  const std::vector<std::string> lost = PSF::properties_lost(points, PSF::Format::las);
  BOOST_TEST((std::find(lost.begin(), lost.end(), "segment_index") != lost.end()));
  BOOST_TEST((std::find(lost.begin(), lost.end(), "normal") != lost.end()));
}

// The writer refuses a coordinate beyond the 32-bit integers at the scale, and a property value
// beyond its field, naming the point; nothing else is silently clamped.
BOOST_AUTO_TEST_CASE(writer_refusals)
{
  las_file::Header h;
  h.scale[0] = h.scale[1] = h.scale[2] = 0.001;
  Point_set points;
  points.insert(Point(0, 0, 0));
  points.insert(Point(2147483.648, 0, 0));  // 2^31 thousandths: one beyond
  std::ostringstream out;
  try {
    las_file::write("output 'o.las'", out, points, h);
    BOOST_FAIL("a coordinate beyond the 32-bit integers was written");
  } catch (const las_file::Error& e) {
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    BOOST_TEST(m.find("output 'o.las': point 2 (counting from 1) has x = 2147483.648") != std::string::npos);
    BOOST_TEST(m.find("32-bit integers") != std::string::npos);
  }
  Point_set ok;
  ok.insert(Point(0, 0, 0));
  ok.insert(Point(2147483.647, 0, 0));  // the largest that fits
  BOOST_TEST(las_file::write("o", out, ok, h));
  auto intensity = ok.add_property_map<int>("intensity", 0).first;
  intensity[Point_set::Index(1)] = 65536;
  try {
    las_file::write("o", out, ok, h);
    BOOST_FAIL("an intensity of 65536 was written");
  } catch (const las_file::Error& e) {
    BOOST_TEST(std::string(e.what()).find("property 'intensity' of point 2 (counting from 1) is 65536, outside") !=
               std::string::npos);
  }
  // Format 1 counts 3-bit returns: 8 does not fit.
  h.format = 1;
  intensity[Point_set::Index(1)] = 0;
  auto returns = ok.add_property_map<std::uint8_t>("return_number", 0).first;
  returns[Point_set::Index(0)] = 8;
  BOOST_CHECK_THROW(las_file::write("o", out, ok, h), las_file::Error);
}

// The header's comment line: exact doubles back, the last such line wins, damaged ones ignored.
BOOST_AUTO_TEST_CASE(header_comment)
{
  las_file::Header h;
  h.minor = 4;
  h.format = 7;
  h.global_encoding = 17;
  h.scale[0] = 0.1 + 0.2, h.scale[1] = 1e-7, h.scale[2] = 3;
  h.offset[0] = 4.5e6 + 0.123456789, h.offset[1] = -1e-300, h.offset[2] = 0;
  las_file::Header back;
  BOOST_REQUIRE(las_file::from_comments("saved by someone\n" + las_file::to_comment(h) + "\n", back));
  BOOST_TEST(back.minor == 4);
  BOOST_TEST(back.format == 7);
  BOOST_TEST(back.global_encoding == 17);
  for (int k = 0; k < 3; ++k) {
    BOOST_TEST(back.scale[k] == h.scale[k]);
    BOOST_TEST(back.offset[k] == h.offset[k]);
  }
  las_file::Header none;
  BOOST_TEST(!las_file::from_comments("intrinsic_simplify LAS header: version 1.2 format 7 global_encoding 0 "
                                      "scale 1 1 1 offset 0 0 0\n", none));  // format 7 is no LAS 1.2 format
  BOOST_TEST(!las_file::from_comments("intrinsic_simplify LAS header: version 1.4 format 6 global_encoding 0 "
                                      "scale 0 1 1 offset 0 0 0\n", none));
  BOOST_TEST(!las_file::from_comments("no header here\n", none));
}

// Reader refusals of the tool's corpus are in bad_input.py; here the two that need a crafted
// header the writer never makes: the counts of LAS 1.4 disagreeing, and the laszip VLR.
BOOST_AUTO_TEST_CASE(reader_refusals)
{
  las_file::Header h;
  h.minor = 4;
  h.format = 1;
  const Point_set points = make_points(10, 1, h);
  std::vector<unsigned char> b = bytes_of(write_file("counts.las", points, h));
  las_file::internal::put<std::uint64_t>(&b[247], 9);  // the legacy count says 10
  const std::string path = path_of("counts_disagree.las");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
  Point_set back;
  std::string comments;
  try {
    PSF::read(path, back, comments);
    BOOST_FAIL("disagreeing counts were read");
  } catch (const PSF::Error& e) {
    BOOST_TEST(std::string(e.what()).find("point counts disagree (legacy 10, LAS 1.4 9)") != std::string::npos);
  }

  // A laszip VLR in an otherwise plain LAS 1.2 file.
  las_file::Header h2;
  std::vector<unsigned char> c = bytes_of(write_file("plain.las", make_points(10, 3, h2), h2));
  std::vector<unsigned char> vlr(54 + 4, 0);
  std::memcpy(&vlr[2], "laszip encoded", 14);
  las_file::internal::put<std::uint16_t>(&vlr[18], 22204);
  las_file::internal::put<std::uint16_t>(&vlr[20], 4);
  c.insert(c.begin() + 227, vlr.begin(), vlr.end());
  las_file::internal::put<std::uint32_t>(&c[96], 227 + 58);
  las_file::internal::put<std::uint32_t>(&c[100], 1);
  const std::string laz = path_of("laszip_vlr.las");
  std::ofstream(laz, std::ios::binary).write(reinterpret_cast<const char*>(c.data()), std::streamsize(c.size()));
  Point_set back2;
  try {
    PSF::read(laz, back2, comments);
    BOOST_FAIL("a LAS file with the laszip VLR was read");
  } catch (const PSF::Error& e) {
    BOOST_TEST(std::string(e.what()).find("LAZ (compressed LAS) is not supported: decompress it with laszip") !=
               std::string::npos);
  }
  // Without the laszip VLR's identity, the same file reads, the VLR skipped.
  c[2 + 227] = 'X';
  std::ofstream(laz, std::ios::binary).write(reinterpret_cast<const char*>(c.data()), std::streamsize(c.size()));
  Point_set back3;
  PSF::read(laz, back3, comments);
  BOOST_TEST(back3.size() == 10u);
}

// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What several tests share: CGAL's data set, a simplification with its radii and report, and the
// refusal of a bad per-point value. Include after Boost.Test.

#ifndef INTRINSIC_SIMPLIFICATION_TEST_TEST_DATA_H
#define INTRINSIC_SIMPLIFICATION_TEST_TEST_DATA_H

#include <CGAL/IO/read_points.h>
#include <CGAL/Intrinsic_simplification/Density_guarantee_checker.h>
#include <CGAL/Intrinsic_simplification/errors.h>
#include <CGAL/intrinsic_simplify_point_set.h>

#include <cmath>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace test_data {

// The points of a file of CGAL's data set (any format CGAL::IO::read_points reads).
template <class Point>
std::vector<Point> read_data_points(const std::string& name)
{
  std::vector<Point> pts;
  BOOST_REQUIRE(CGAL::IO::read_points(std::string(INTRINSIC_SIMPLIFICATION_DATA) + "/" + name, std::back_inserter(pts)));
  return pts;
}

template <class Point>
struct Reported_run
{
  std::vector<Point> samples;
  std::vector<double> radii;
  CGAL::Intrinsic_simplification::Density_report report;
};

// The sequential simplification of `pts` with the named parameters `np`, its insertion radii and
// its density report.
template <class Point, class NamedParameters>
Reported_run<Point> simplify_with_report(const std::vector<Point>& pts, const NamedParameters& np)
{
  namespace ISP = CGAL::Intrinsic_simplification::parameters;
  Reported_run<Point> r;
  CGAL::intrinsic_simplify_point_set<CGAL::Sequential_tag>(
      pts, std::back_inserter(r.samples),
      ISP::combine(ISP::insertion_radii(std::ref(r.radii)), ISP::density_report(std::ref(r.report)), np));
  return r;
}

// `points` (pairs of a point and its per-point value, the one of point 17 bad: `bad`) are
// refused by `simplify(points)` with a message naming the function, `parameter`, the point and
// its value, and by `resample(points, out)` with `out` left empty; `points` stay as they were.
template <class Pair, class Simplify, class Resample>
void check_bad_value_refused(std::vector<Pair>& points, double bad, const std::string& parameter,
                             const Simplify& simplify, const Resample& resample)
{
  namespace IS = CGAL::Intrinsic_simplification;
  const std::vector<Pair> copy = points;
  const auto same = [&] {
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!(points[i].first == copy[i].first) ||
          !(points[i].second == copy[i].second || (std::isnan(points[i].second) && std::isnan(copy[i].second))))
        return false;
    return true;
  };
  try {
    simplify(points);
    BOOST_ERROR(parameter << " " << bad << " was not refused");
  } catch (const IS::Invalid_input& e) {
    const std::string what = e.what();
    BOOST_TEST_MESSAGE("refused: " << what);
    BOOST_TEST(what.find("intrinsic_simplify_point_set()") != std::string::npos);
    BOOST_TEST(what.find(parameter) != std::string::npos);
    BOOST_TEST(what.find("point 17 is " + IS::internal::number(bad)) != std::string::npos);
    BOOST_TEST(what.find("> 0") != std::string::npos);
  }
  BOOST_TEST(same());
  std::vector<std::pair<typename Pair::first_type, typename CGAL::Kernel_traits<typename Pair::first_type>::Kernel::Vector_3> > out;
  BOOST_CHECK_THROW(resample(points, out), IS::Invalid_input);
  BOOST_TEST(out.empty());
  BOOST_TEST(same());
}

} // namespace test_data

#endif // INTRINSIC_SIMPLIFICATION_TEST_TEST_DATA_H

#pragma once
// A brute-force push function, written from MODEL.md section 2 only and
// independent of the library's code (it uses no hull, no edge and no exact
// predicate of partfeed):
//
//   r(theta) = max over all vertices v of <v - C, u(theta)>,
//
// sampled at N equally spaced angles, in doubles. Each sample walks to its
// lower neighbour while r decreases; where it stops is a (sampled) local
// minimum, and the share of samples that reach it is its probability.
//
// The sampled structure is then refined analytically: between two samples
// whose maximising vertices differ, r switches from one sinusoid
// <a, u(theta)> to another; the switch is where they are equal, at the
// direction perpendicular to b - a (computed from the exact difference, so to
// full double precision). A local minimum of r is a switch where r goes from
// decreasing to increasing; a local maximum is the peak |v| at the direction
// of v inside the range where v maximises. Basins run from a maximum to the
// next one; their widths give the refined probabilities.

#include <cstddef>
#include <string>
#include <vector>

#include "partfeed/rational.h"

namespace partfeed::test {

class Push_oracle {
 public:
  // `vertices`: any polygon (or point set) with `center_of_mass` strictly
  // inside its convex hull. `samples`: grid size, a power of two >= 1024.
  Push_oracle(const std::vector<Rational_point>& vertices, const Rational_point& center_of_mass,
              std::size_t samples = std::size_t{1} << 16);

  // r(theta) by brute force over all vertices.
  double radius(double theta_radians) const;

  std::size_t samples() const { return radius_.size(); }
  double sample_width() const;  // radians

  // Refined local minima (stable orientations), radians in [0, 2 pi),
  // increasing; maxima()[j] is the maximum that begins the basin of
  // minima()[j], so maxima()[j] < minima()[j] < maxima()[j + 1] cyclically.
  const std::vector<double>& minima() const { return minima_; }
  const std::vector<double>& maxima() const { return maxima_; }
  // r at each refined minimum.
  const std::vector<double>& minimum_radii() const { return minimum_radii_; }
  // Refined basin widths (radians) divided by 2 pi.
  std::vector<double> refined_probabilities() const;
  // Fraction of the N samples whose descent ends at each minimum.
  const std::vector<double>& sampled_probabilities() const { return sampled_probability_; }

  // Index of the minimum reached by descending along the samples from the
  // sample nearest theta. Meaningful away from the maxima (a few samples).
  std::size_t descend(double theta_radians) const;
  // Index of the refined basin [maxima[j], maxima[j+1]) that contains theta.
  std::size_t refined_basin(double theta_radians) const;
  // Smallest angular distance from theta to a refined maximum (radians).
  double distance_to_maximum(double theta_radians) const;

  // How far the part is from a degenerate configuration that doubles cannot
  // classify or sampling cannot resolve:
  // - smallest gap (radians) between two consecutive extrema;
  double smallest_extremum_gap() const { return smallest_gap_; }
  // - smallest |slope| of r at a switch (a slope near zero means the foot of
  //   the perpendicular is near an end of the edge), relative to the part's
  //   size; and whether a switch was too close to another to refine.
  double smallest_relative_switch_slope() const { return smallest_slope_; }
  // True when every sampled minimum matched a refined one and the refined
  // extrema alternate; false means the oracle itself is unsure.
  bool consistent() const { return consistent_; }
  // Well enough conditioned for every comparison (sampled probabilities
  // included): gaps of at least `min_gap_samples` samples and slopes above
  // 1e-9 of the part's size.
  bool well_conditioned(double min_gap_samples = 4) const;

  // Largest k with F(theta + 2 pi / k) = F(theta) + 2 pi / k to within
  // `tolerance_degrees` (minima and maxima both shifted onto themselves).
  // `deviation_degrees[k]` (if given) receives, for each k from 1 to the
  // number of minima that divides it, the smallest worst-case mismatch in
  // degrees over the cyclic shifts (infinity when k does not divide).
  int symmetry_order(double tolerance_degrees, std::vector<double>* deviation_degrees = nullptr) const;

  // Human-readable summary, for failure messages.
  std::string describe() const;

 private:
  struct Vertex {
    double x, y;              // v - C, rounded once from the exact value
    Rational exact_x, exact_y;  // v - C exactly
  };
  std::size_t argmax(double theta) const;
  double support(std::size_t vertex, double theta) const;
  double slope(std::size_t vertex, double theta) const;
  double switch_angle(std::size_t from, std::size_t to) const;
  void resolve(std::size_t from, std::size_t to, double lo, double hi, int depth);

  std::vector<Vertex> vertices_;
  double size_ = 0;  // largest |v - C|
  std::vector<double> radius_;            // r at the samples
  std::vector<std::size_t> sample_argmax_;
  std::vector<std::size_t> sample_destination_;  // descent result (sample index)
  std::vector<std::size_t> sample_minimum_;      // refined minimum reached by each discrete minimum
  struct Switch {
    double angle;
    std::size_t from, to;
  };
  std::vector<Switch> switches_;
  std::vector<double> minima_, maxima_, minimum_radii_;
  std::vector<double> sampled_probability_;
  double smallest_gap_ = 0;
  double smallest_slope_ = 0;
  bool consistent_ = true;
};

// Signed angular difference a - b, in (-pi, pi].
double angle_difference(double a, double b);
// theta reduced to [0, 2 pi).
double normalized_angle(double theta);

}  // namespace partfeed::test

// tests/scipy.cpp: the toolkit against SciPy's Rotation, in double: the test vectors of
// tests/data/scipy_rotations.txt (written by scripts/scipy_test_vectors.py with SciPy 1.10.1, each
// number a hexadecimal double, so SciPy's bits), for what Eigen lacks or spells differently: the
// 24 Euler sequences in SciPy's canonical ranges and its gimbal-lock choice (the third angle 0),
// from_matrix at 180° and near the identity, as_rotvec, the weighted mean, align_vectors (Wahba's
// problem) and Slerp. Nothing is installed at test time.
//
// Tolerances, with eps = 2^-52: both libraries are within a few eps of the exact value of the
// same inputs, so each bound is the sum of two. Quaternions are compared as rotations (±q):
// from_euler and from_matrix within 8 eps (each library's products or Shepperd-style formula, about
// 3 eps; observed below); rotation vectors within 8 eps relative to their length θ (an atan2 and a
// quotient each); Euler angles within 32 eps / sin d, d the middle angle's distance from its ends
// (the first and third are ill-conditioned by 1/sin d in both libraries), and the middle within
// 16 eps plus SciPy 1.10's arccos error near the ends (below). Observed (GCC 12 and Clang 16):
// printed with HAMILTON_TEST_WORST=1.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <hamilton/attitude.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/from_matrix.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_vector.hpp>

#include "support/worst_case.hpp"

namespace {

using hamilton::quaternion;
using hamilton::vec3;
using hamilton_test::worst_cases;
constexpr double eps = 0x1p-52;

struct vector_line {
  std::string kind, sequence;
  std::vector<double> numbers;
};

std::vector<vector_line> read_vectors(const std::string& kind) {
  std::ifstream file(HAMILTON_SCIPY_DATA);
  REQUIRE(file.good());
  std::vector<vector_line> lines;
  std::string text;
  while (std::getline(file, text)) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream in(text);
    vector_line line;
    in >> line.kind;
    if (line.kind != kind) continue;
    if (kind == "euler" || kind == "from_euler") in >> line.sequence;
    std::string number;
    while (in >> number) line.numbers.push_back(std::strtod(number.c_str(), nullptr));
    lines.push_back(line);
  }
  return lines;
}

quaternion<double> quaternion_at(const std::vector<double>& n, std::size_t i) { return {n[i], n[i + 1], n[i + 2], n[i + 3]}; }
double distance(const quaternion<double>& p, const quaternion<double>& q) {
  return std::sqrt((p.w - q.w) * (p.w - q.w) + (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}
double rotation_distance(const quaternion<double>& p, const quaternion<double>& q) { return std::fmin(distance(p, q), distance(p, -q)); }
/** |x − y| modulo 2π (±π are the same first or third angle). */
double angle_difference(double x, double y) {
  const double t = std::fabs(x - y);
  return std::fmin(t, std::fabs(t - 2 * std::numbers::pi));
}

}  // namespace

TEST_CASE("to_euler(seq, q) == SciPy as_euler(seq) in all 24 sequences, within 32 eps / sin d, and at gimbal lock SciPy's choice") {
  const std::vector<vector_line> lines = read_vectors("euler");
  REQUIRE(lines.size() == 24 * 28);
  int locks = 0;
  for (const vector_line& line : lines) {
    const hamilton::euler_sequence seq = *hamilton::euler_sequence::parse(line.sequence);
    const quaternion<double> q = quaternion_at(line.numbers, 0);
    const vec3<double> scipy{line.numbers[4], line.numbers[5], line.numbers[6]};
    const hamilton::euler_angles<double> e = to_euler(seq, q);
    INFO(line.sequence << " q " << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z << "\nhamilton " << e.angles.x << ' ' << e.angles.y
                       << ' ' << e.angles.z << (e.gimbal_lock ? " (gimbal lock)" : "") << "\nSciPy    " << scipy.x << ' ' << scipy.y << ' '
                       << scipy.z);
    const double pi = std::numbers::pi;
    const double d = std::fmax(seq.proper() ? std::fmin(scipy.y, pi - scipy.y) : pi / 2 - std::fabs(scipy.y), 0.0);
    // SciPy 1.10 takes the middle angle as an arccos of a rounded matrix entry (x within 4 eps):
    // off by up to 4 eps / sin d, and by √(8 eps) (4e-8) at the ends, where arccos' slope is infinite
    const double scipy_middle_error = std::fmin(4 * eps / std::sin(d), std::sqrt(8 * eps));
    worst_cases().record<double>("to_euler vs SciPy as_euler, middle, eps", std::fabs(e.angles.y - scipy.y) / eps);
    CHECK(std::fabs(e.angles.y - scipy.y) <= 16 * eps + scipy_middle_error);
    if (e.gimbal_lock) {
      ++locks;
      CHECK(scipy.z == 0);  // SciPy sets the third angle to 0 too
      CHECK((e.angles.z == 0 && !std::signbit(e.angles.z)));
      CHECK(angle_difference(e.angles.x, scipy.x) <= 32 * eps);
    } else {
      const double outer = std::fmax(angle_difference(e.angles.x, scipy.x), angle_difference(e.angles.z, scipy.z)) * std::sin(d);
      worst_cases().record<double>("to_euler vs SciPy as_euler, first and third, eps / sin d", outer / eps);
      CHECK(outer <= 32 * eps);
    }
  }
  CHECK(locks == 24 * 4);  // the four built at gimbal lock in each sequence, and no other
}

TEST_CASE("from_euler(seq, a) == SciPy from_euler(seq, a) within 8 eps (as ±q), all 24 sequences") {
  const std::vector<vector_line> lines = read_vectors("from_euler");
  REQUIRE(lines.size() == 24 * 8);
  for (const vector_line& line : lines) {
    const hamilton::euler_sequence seq = *hamilton::euler_sequence::parse(line.sequence);
    const vec3<double> angles{line.numbers[0], line.numbers[1], line.numbers[2]};
    const double error = rotation_distance(from_euler(seq, angles), quaternion_at(line.numbers, 3));
    worst_cases().record<double>("from_euler vs SciPy, eps", error / eps);
    INFO(line.sequence << ' ' << angles.x << ' ' << angles.y << ' ' << angles.z);
    CHECK(error <= 8 * eps);
  }
}

TEST_CASE("from_matrix(m) == SciPy from_matrix(m) within 8 eps (as ±q): random, 180 degree turns, near the identity; to_matrix of SciPy's q is m within 8 eps (as_matrix)") {
  const std::vector<vector_line> lines = read_vectors("matrix");
  REQUIRE(lines.size() == 72);
  for (const vector_line& line : lines) {
    const std::vector<double>& n = line.numbers;
    const hamilton::mat3<double> m{{{n[0], n[1], n[2]}, {n[3], n[4], n[5]}, {n[6], n[7], n[8]}}};
    const quaternion<double> h = from_matrix(m);
    const double error = rotation_distance(h, quaternion_at(n, 9));
    worst_cases().record<double>("from_matrix vs SciPy, eps", error / eps);
    INFO("m " << n[0] << ' ' << n[1] << ' ' << n[2] << " / " << n[3] << ' ' << n[4] << ' ' << n[5] << " / " << n[6] << ' ' << n[7] << ' ' << n[8]);
    CHECK(error <= 8 * eps);
    CHECK(h.w >= 0);
    // as_matrix: to_matrix of SciPy's quaternion is m again within 8 eps entrywise: SciPy's q is
    // within about 1.5 eps of m's exact quaternion (its from_matrix, compared above), which moves
    // an entry, a quadratic form in q with coefficients up to 2, by up to 4 times that, and
    // to_matrix's own rounding is 2 eps. Observed: 3 eps.
    const hamilton::mat3<double> back = to_matrix(quaternion_at(n, 9));
    double largest = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) largest = std::fmax(largest, std::fabs(back.m[i][j] - m.m[i][j]));
    worst_cases().record<double>("to_matrix(SciPy's q) vs the matrix (as_matrix), eps", largest / eps);
    CHECK(largest <= 8 * eps);
  }
}

TEST_CASE("to_rotation_vector(q) == SciPy as_rotvec() within 8 eps relative, down to 1e-12 rad; from_rotation_vector of it ±q") {
  const std::vector<vector_line> lines = read_vectors("rotvec");
  REQUIRE(lines.size() == 67);
  for (const vector_line& line : lines) {
    const quaternion<double> q = quaternion_at(line.numbers, 0);
    const vec3<double> scipy{line.numbers[4], line.numbers[5], line.numbers[6]};
    const vec3<double> h = to_rotation_vector(q);
    const double length = std::sqrt(scipy.x * scipy.x + scipy.y * scipy.y + scipy.z * scipy.z);
    const double error = std::sqrt((h.x - scipy.x) * (h.x - scipy.x) + (h.y - scipy.y) * (h.y - scipy.y) + (h.z - scipy.z) * (h.z - scipy.z));
    worst_cases().record<double>("to_rotation_vector vs SciPy as_rotvec, eps relative", error / (eps * length));
    INFO("q " << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z);
    CHECK(error <= 8 * eps * length);
    CHECK(rotation_distance(from_rotation_vector(scipy), q) <= 8 * eps);
  }
}

// The mean and align_vectors are top eigenvectors: an eigenvector moves by at most ‖δM‖ / gap
// under a perturbation δM of its matrix (Davis and Kahan's sin θ theorem), so each tolerance is
// the two libraries' ‖δM‖ over the gap that SciPy's data line states (relative to Σ wᵢ, or to
// Σ wᵢ|fᵢ||tᵢ|). Forming Σ wᵢ qᵢ qᵢᵀ rounds each entry by (n + 2) eps of Σ wᵢ (n sums, the weight
// times two components); the Jacobi rotations add a few eps of ‖M‖, as LAPACK's eigh does on
// SciPy's side: tolerance 2 (n + 8) eps / gap. For Wahba's K, the directions (2 eps each), the
// weights' quotients and the sums give (n + 6) eps of Σ eᵢ on each entry of B, and each entry of
// K is a sum or difference of up to three of them: tolerance 8 (n + 8) eps / gap. Observed: below.
TEST_CASE("mean(rotations, weights) == SciPy Rotation.mean(weights) within 2 (n + 8) eps / gap, whatever the inputs' signs; mean(rotations) where the weights are 1") {
  const std::vector<vector_line> lines = read_vectors("mean");
  REQUIRE(lines.size() == 24);
  for (const vector_line& line : lines) {
    const std::vector<double>& v = line.numbers;
    const std::size_t n = std::size_t(v[0]);
    REQUIRE(v.size() == 1 + n + 4 * n + 4 + 1);
    const std::vector<double> weights(v.begin() + 1, v.begin() + 1 + std::ptrdiff_t(n));
    std::vector<quaternion<double>> rotations;
    for (std::size_t i = 0; i < n; ++i) rotations.push_back(quaternion_at(v, 1 + n + 4 * i));
    const quaternion<double> scipy = quaternion_at(v, 1 + 5 * n);
    const double gap = v.back();
    const quaternion<double> h = mean(rotations, weights);
    const double error = rotation_distance(h, scipy), tolerance = 2 * double(n + 8) * eps / gap;
    worst_cases().record<double>("mean vs SciPy, eps * gap", error * gap / eps);
    INFO("n " << n << " gap " << gap << " hamilton " << h.w << ' ' << h.x << ' ' << h.y << ' ' << h.z << " SciPy " << scipy.w << ' '
              << scipy.x << ' ' << scipy.y << ' ' << scipy.z);
    CHECK(error <= tolerance);
    CHECK(h.w >= 0);
    if (std::all_of(weights.begin(), weights.end(), [](double w) { return w == 1; })) CHECK(mean(rotations) == h);
  }
}

TEST_CASE("align_vectors(from, to, weights) == SciPy align_vectors(to, from, weights) within 8 (n + 8) eps / gap, lengths from 1e-3 to 1e3 and noise; the accelerometer and magnetometer fix") {
  constexpr double root_eps = 0x1p-26;
  const std::vector<vector_line> lines = read_vectors("align");
  REQUIRE(lines.size() == 25);
  int well_posed = 0;
  for (const vector_line& line : lines) {
    const std::vector<double>& v = line.numbers;
    const std::size_t n = std::size_t(v[0]);
    REQUIRE(v.size() == 1 + n + 6 * n + 4 + 1);
    const std::vector<double> weights(v.begin() + 1, v.begin() + 1 + std::ptrdiff_t(n));
    std::vector<vec3<double>> from, to;
    for (std::size_t i = 0; i < n; ++i) {
      from.push_back({v[1 + n + 3 * i], v[2 + n + 3 * i], v[3 + n + 3 * i]});
      to.push_back({v[1 + 4 * n + 3 * i], v[2 + 4 * n + 3 * i], v[3 + 4 * n + 3 * i]});
    }
    const quaternion<double> scipy = quaternion_at(v, 1 + 7 * n);
    const double gap = v.back();
    const quaternion<double> h = align_vectors(from, to, weights);
    const double error = rotation_distance(h, scipy), tolerance = 8 * double(n + 8) * eps / gap;
    worst_cases().record<double>("align_vectors vs SciPy, eps * gap", error * gap / eps);
    INFO("n " << n << " gap " << gap << " hamilton " << h.w << ' ' << h.x << ' ' << h.y << ' ' << h.z << " SciPy " << scipy.w << ' '
              << scipy.x << ' ' << scipy.y << ' ' << scipy.z);
    CHECK(error <= tolerance);
    CHECK(h.w >= 0);
    // try_align_vectors refuses a gap at most √eps of Σ eᵢ; SciPy's gap and ours differ by the
    // rounding above, so only gaps clear of the threshold by a factor 2 are checked
    const std::optional<quaternion<double>> checked = try_align_vectors(from, to, weights);
    if (gap > 2 * root_eps) {
      CHECK((checked && *checked == h));
      ++well_posed;
    } else if (gap < root_eps / 2) {
      CHECK(!checked);
    }
  }
  CHECK(well_posed >= 20);
}

TEST_CASE("slerp(p, q, t) == SciPy Slerp([0, 1], [p, q])(t) within 8 eps (as ±q)") {
  const std::vector<vector_line> lines = read_vectors("slerp");
  REQUIRE(lines.size() == 32);
  for (const vector_line& line : lines) {
    const std::vector<double>& v = line.numbers;
    const double t = v[0];
    const quaternion<double> p = quaternion_at(v, 1), q = quaternion_at(v, 5), scipy = quaternion_at(v, 9);
    const quaternion<double> h = slerp(p, q, t);
    const double error = rotation_distance(h, scipy);
    worst_cases().record<double>("slerp vs SciPy Slerp, eps", error / eps);
    INFO("t " << t << " p " << p.w << ' ' << p.x << ' ' << p.y << ' ' << p.z << " q " << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z);
    CHECK(error <= 8 * eps);
  }
}

#include "hvi/contact/node_to_segment.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/core/vec3.hpp"

namespace hvi::contact {

namespace {

constexpr int kMaxProjectionIterations = 10;
constexpr double kNewtonTolerance = 1e-12;  // on the step in (xi, eta), whose range is 2
constexpr int kCellBits = 21;               // per axis, so a cell key packs into 63 bits
constexpr std::int64_t kMaxCell = (std::int64_t{1} << kCellBits) - 1;

// The segment as x(xi, eta) = a0 + a1 xi + a2 eta + a3 xi eta (the same patch as sum phi_j x_j):
// its derivatives are then x_xi = a1 + a3 eta, x_eta = a2 + a3 xi and x_xieta = a3.
struct Bilinear {
  double a0[3], a1[3], a2[3], a3[3];
};

Bilinear bilinear_of(const std::array<double, 12>& x) {
  Bilinear p;
  for (int c = 0; c < 3; ++c) {
    const double x0 = x[c], x1 = x[3 + c], x2 = x[6 + c], x3 = x[9 + c];
    p.a0[c] = 0.25 * (x0 + x1 + x2 + x3);
    p.a1[c] = 0.25 * (-x0 + x1 + x2 - x3);
    p.a2[c] = 0.25 * (-x0 - x1 + x2 + x3);
    p.a3[c] = 0.25 * (x0 - x1 + x2 - x3);
  }
  return p;
}

struct Projection {
  double xi = 0.0, eta = 0.0;
  double r[3]{};
  double n[3]{};
};

// Closest point R of s on the patch: Newton's method on the stationarity of 1/2 |x(xi, eta) - s|^2,
// i.e. (x - s).x_xi = (x - s).x_eta = 0, from the centre. For a parallelogram one step is exact. Far
// from a warped patch the full Hessian can be indefinite; then the Gauss-Newton one (without the
// (x - s).x_xieta term), positive for any non-degenerate face, still descends. False when R lies
// outside the face by more than kSegmentEdgeTolerance or the face is degenerate.
bool project_onto_patch(const Bilinear& p, const double* s, Projection& out) {
  double xi = 0.0, eta = 0.0;
  bool was_out_of_bounds = false;
  for (int it = 0; it < kMaxProjectionIterations; ++it) {
    double t1[3], t2[3], d[3];
    for (int c = 0; c < 3; ++c) {
      t1[c] = p.a1[c] + p.a3[c] * eta;
      t2[c] = p.a2[c] + p.a3[c] * xi;
      d[c] = p.a0[c] + p.a1[c] * xi + p.a2[c] * eta + p.a3[c] * xi * eta - s[c];
    }
    const double r1 = dot3(d, t1), r2 = dot3(d, t2);
    const double h11 = dot3(t1, t1), h22 = dot3(t2, t2), h12_gauss = dot3(t1, t2);
    double h12 = h12_gauss + dot3(d, p.a3);
    double det = h11 * h22 - h12 * h12;
    if (!(det > 1e-12 * h11 * h22)) {
      h12 = h12_gauss;
      det = h11 * h22 - h12 * h12;
      if (!(det > 0.0)) return false;
    }
    double dxi = (h12 * r2 - h22 * r1) / det;
    double deta = (h12 * r1 - h11 * r2) / det;
    // Steps of at most half the face: from the centre of a strongly warped face, deep behind it, the
    // full step overshoots far beyond where the bilinear patch describes the surface.
    const double longest = std::max(std::abs(dxi), std::abs(deta));
    if (longest > 1.0) {
      dxi /= longest;
      deta /= longest;
    }
    // Kept within [-2, 2]^2. Pushed against that bound twice running, the closest point lies well
    // beyond the face (most candidates of the grid search are the neighbours of the right face):
    // give up instead of iterating on.
    const bool out_of_bounds = std::abs(xi + dxi) > 2.0 || std::abs(eta + deta) > 2.0;
    if (out_of_bounds && was_out_of_bounds) return false;
    was_out_of_bounds = out_of_bounds;
    xi = std::clamp(xi + dxi, -2.0, 2.0);
    eta = std::clamp(eta + deta, -2.0, 2.0);
    if (longest <= kNewtonTolerance) break;
  }
  constexpr double limit = 1.0 + kSegmentEdgeTolerance;
  if (!(std::abs(xi) <= limit && std::abs(eta) <= limit)) return false;
  xi = std::clamp(xi, -1.0, 1.0);
  eta = std::clamp(eta, -1.0, 1.0);
  double t1[3], t2[3];
  for (int c = 0; c < 3; ++c) {
    t1[c] = p.a1[c] + p.a3[c] * eta;
    t2[c] = p.a2[c] + p.a3[c] * xi;
    out.r[c] = p.a0[c] + p.a1[c] * xi + p.a2[c] * eta + p.a3[c] * xi * eta;
  }
  const double n[3] = {t1[1] * t2[2] - t1[2] * t2[1], t1[2] * t2[0] - t1[0] * t2[2], t1[0] * t2[1] - t1[1] * t2[0]};
  const double length = std::sqrt(dot3(n, n));
  if (!(length > 0.0)) return false;
  for (int c = 0; c < 3; ++c) out.n[c] = n[c] / length;
  out.xi = xi;
  out.eta = eta;
  return true;
}

// Where a slave can touch a segment, as necessary conditions cheaper than a projection: R lies in
// the convex hull of the corners (the phi_j are >= 0), so within `extent` of the centre c and within
// `warp` of the plane through c normal to n_c, the normal at the centre; the slave lies d along the
// normal at R from R with |d| < max(depth, radius), and that normal leans from n_c by at most `tilt`
// (a sine): x_xi x x_eta is linear in (xi, eta), so over the face it stays in the cone of its corner
// values. A degenerate centre normal leaves n_c = 0 and tilt = 1: a sphere of the same reach.
struct Face {
  Bilinear patch;
  double normal[3];  // n_c
  double extent;     // largest corner distance from the centre
  double warp;       // largest corner distance from the centre plane
  double tilt;
  double depth;
  std::uint64_t key;       // grid cell of the centre, on its level's grid
  std::uint32_t segment;   // index into the input
  std::uint32_t body;      // index into the table of bodies
  std::uint32_t level;     // size class: its grid's cells are 2^level times the finest
};

Face face_of(const Segment& g, std::uint32_t segment, std::uint32_t body) {
  Face f;
  f.patch = bilinear_of(g.x);
  const Bilinear& p = f.patch;
  const auto cross = [](const double* a, const double* b, double* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  double n0[3], n1[3], n2[3];  // x_xi x x_eta = n0 + xi n1 + eta n2
  cross(p.a1, p.a2, n0);
  cross(p.a1, p.a3, n1);
  cross(p.a3, p.a2, n2);
  const double length = std::sqrt(dot3(n0, n0));
  for (int c = 0; c < 3; ++c) f.normal[c] = length > 0.0 ? n0[c] / length : 0.0;
  f.extent = f.warp = 0.0;
  f.tilt = length > 0.0 ? 0.0 : 1.0;
  for (int k = 0; k < 4; ++k) {
    const double e[3] = {g.x[3 * k] - p.a0[0], g.x[3 * k + 1] - p.a0[1], g.x[3 * k + 2] - p.a0[2]};
    f.extent = std::max(f.extent, std::sqrt(dot3(e, e)));
    f.warp = std::max(f.warp, std::abs(dot3(e, f.normal)));
    const double xi = (k == 1 || k == 2) ? 1.0 : -1.0, eta = k >= 2 ? 1.0 : -1.0;
    const double n[3] = {n0[0] + xi * n1[0] + eta * n2[0], n0[1] + xi * n1[1] + eta * n2[1],
                         n0[2] + xi * n1[2] + eta * n2[2]};
    const double nn = dot3(n, n), along = dot3(n, f.normal);
    if (nn == 0.0) continue;  // adds nothing to the cone
    f.tilt = along > 0.0 ? std::max(f.tilt, std::sqrt(std::max(0.0, 1.0 - along * along / nn))) : 1.0;
  }
  f.depth = std::max(g.depth, 0.0);
  f.segment = segment;
  f.body = body;
  return f;
}

// Margin on the reach for the projections accepted up to kSegmentEdgeTolerance outside the face.
constexpr double kReachMargin = 4.0 * kSegmentEdgeTolerance;

bool may_touch(const Face& f, const double* s, double radius) {
  const double* c = f.patch.a0;
  const double e[3] = {s[0] - c[0], s[1] - c[1], s[2] - c[2]};
  const double d = std::max(f.depth, radius);
  const double slack = kReachMargin * (f.extent + d);
  const double along = dot3(e, f.normal);
  if (std::abs(along) > d + f.warp + slack) return false;
  const double across = f.extent + d * f.tilt + slack;
  return dot3(e, e) - along * along <= across * across;
}

// Sorted-key grid over the segment centres (only occupied cells cost memory, so a surface in a large
// domain is cheap). The key puts x in the low bits: the 3 cells of a stencil row are one key range.
std::uint64_t cell_key(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return static_cast<std::uint64_t>(iz) << (2 * kCellBits) | static_cast<std::uint64_t>(iy) << kCellBits |
         static_cast<std::uint64_t>(ix);
}

// Cell coordinate in [0, kMaxCell], 1 + the cell counted from the lowest segment centre. Clamping is
// monotone and moves neighbours by at most one cell together, so the 27-cell stencil stays complete;
// what lands in a clamped end cell is only a candidate more.
std::int64_t cell_coordinate(double x, double lo, double inv_cell) {
  double q = std::floor((x - lo) * inv_cell) + 1.0;
  if (!(q >= 0.0)) q = 0.0;  // also NaN
  if (q > static_cast<double>(kMaxCell)) q = static_cast<double>(kMaxCell);
  return static_cast<std::int64_t>(q);
}

// The slave is a node of the segment's element (a corner or one of the other four).
bool owns_node(const Segment& segment, std::int64_t node) {
  if (node < 0) return false;
  return std::find(segment.node_id.begin(), segment.node_id.end(), node) != segment.node_id.end() ||
         std::find(segment.back_node_id.begin(), segment.back_node_id.end(), node) != segment.back_node_id.end();
}

// A face the slave may meet: it projects onto the face, inside the face's slab.
struct Candidate {
  std::size_t segment = 0;
  double distance2 = 0.0;  // |s - r|^2
  double extent = 0.0;     // the face's (Face::extent)
  Projection projection;
};

// Distances within this fraction of the nearest face's extent count as equal: the faces about a
// vertex or an edge the slave projects onto (equal in exact arithmetic, not after round-off).
constexpr double kTieTolerance = 1e-9;

// Adds f's segment to the candidates when the slave projects onto it inside its slab.
void consider(const Face& f, const Slave& slave, std::span<const Segment> segments, std::vector<Candidate>& out) {
  const double* s = slave.x;
  if (!may_touch(f, s, slave.radius)) return;
  const Segment& g = segments[f.segment];
  if (owns_node(g, slave.node_id)) return;
  Projection p;
  if (!project_onto_patch(f.patch, s, p)) return;
  const double d[3] = {s[0] - p.r[0], s[1] - p.r[1], s[2] - p.r[2]};
  // Candidates: the faces whose slab, depth behind and max(depth, radius) in front, holds the slave.
  const double normal_distance = dot3(p.n, d);
  if (!(normal_distance > -g.depth && normal_distance < std::max(g.depth, slave.radius))) return;
  out.push_back({f.segment, dot3(d, d), f.extent, p});
}

// The face the slave meets: its nearest candidate, of the smaller id among equally near ones, so the
// choice depends on the geometry and the ids only, not on the order of the input. The slave meets the
// partner surface at its nearest face, whether it is in front of that face or behind it (the caller
// then checks the penetration against that face only): a node that has just crossed the front face of
// a block near its edge also lies behind the side face there, but it is only as deep inside the block
// as it is behind the front face. Taking the nearest face among those the slave is behind instead
// pulls nodes that have not crossed the front face, or have left it, onto the side faces with up to
// an element of penetration (tests/mpi/fem_block_collision.cpp: an energy error of 36 % when two
// blocks part).
//
// Where the slave projects onto a vertex or an edge, the faces about it are equally near, and which
// one wins is decided by round-off: its normal then pushes the slave, and each face's normal leans
// the other way. The pole of a sphere pressed into a plate's centre node was pushed sideways by
// whichever of the four faces round-off chose, so 1 and 2 ranks (another summation order of the
// nodal forces) parted after 2.9 us. The normal is therefore the mean of the tied faces' normals,
// summed in id order (the vertex normal, the bisector at an edge), and the nearest one's if they
// cancel (the two sides of a sheet).
std::size_t choose_nearest(std::vector<Candidate>& candidates, std::span<const Segment> segments, double normal[3]) {
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return segments[a.segment].id < segments[b.segment].id;
  });
  std::size_t best = 0;
  for (std::size_t k = 1; k < candidates.size(); ++k)
    if (candidates[k].distance2 < candidates[best].distance2) best = k;
  const double tie = std::sqrt(candidates[best].distance2) + kTieTolerance * candidates[best].extent;
  double sum[3] = {0.0, 0.0, 0.0};
  for (const Candidate& c : candidates)
    if (c.distance2 <= tie * tie)
      for (int a = 0; a < 3; ++a) sum[a] += c.projection.n[a];
  const double length = std::sqrt(dot3(sum, sum));
  for (int a = 0; a < 3; ++a) normal[a] = length > 1e-3 ? sum[a] / length : candidates[best].projection.n[a];
  return best;
}

}  // namespace

std::vector<ContactHit> find_node_to_segment_contacts(std::span<const Slave> slaves,
                                                      std::span<const Segment> segments,
                                                      const std::function<bool(int, int)>& pair,
                                                      const std::function<PenaltySettings(int, int)>& settings,
                                                      double dt_c, double dt) {
  std::vector<ContactHit> hits;
  if (slaves.empty() || segments.empty()) return hits;

  // pair() once per pair of bodies (deck bodies: a handful), not once per candidate: partners[a] lists
  // the bodies whose segments the slaves of body a see.
  std::vector<int> bodies;
  const auto note_body = [&](int body) {
    if (bodies.empty() || bodies.back() != body) bodies.push_back(body);  // inputs come in runs of a body
  };
  for (const Slave& s : slaves) note_body(s.body);
  for (const Segment& g : segments) note_body(g.body);
  std::sort(bodies.begin(), bodies.end());
  bodies.erase(std::unique(bodies.begin(), bodies.end()), bodies.end());
  const std::size_t nb = bodies.size();
  const auto body_index = [&](int body) {
    return static_cast<std::size_t>(std::lower_bound(bodies.begin(), bodies.end(), body) - bodies.begin());
  };
  std::vector<std::vector<std::uint32_t>> partners(nb);
  for (std::size_t a = 0; a < nb; ++a)
    for (std::size_t b = 0; b < nb; ++b)
      if (pair(bodies[a], bodies[b])) partners[a].push_back(static_cast<std::uint32_t>(b));

  // A slave in contact lies less than max(depth, radius) from R, and R within `extent` of the centre:
  // with cells at least that large, the 27 cells about the slave hold every segment it can touch.
  // One cell size for all would be set by the largest face (a graded plate: 12 mm at its edges, 1 mm
  // under the impactor), and every slave would then test hundreds of small faces. So the faces come
  // in size classes, each on its own grid with cells 2^level times the finest reach, and a slave
  // looks at the 27 cells about it on every level (a handful).
  const std::size_t m = segments.size();
  std::vector<Face> faces(m);
  std::vector<double> reach(m);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  double max_radius = 0.0;
  for (const Slave& s : slaves) max_radius = std::max(max_radius, s.radius);
  double min_reach = HUGE_VAL;
  for (std::size_t j = 0; j < m; ++j) {
    const auto body = static_cast<std::uint32_t>(body_index(segments[j].body));
    faces[j] = face_of(segments[j], static_cast<std::uint32_t>(j), body);
    reach[j] = (1.0 + kReachMargin) * (faces[j].extent + faces[j].depth + max_radius);
    if (reach[j] > 0.0) min_reach = std::min(min_reach, reach[j]);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], faces[j].patch.a0[a]);
  }
  if (!(min_reach < HUGE_VAL)) return hits;  // points with no depth and no radius can never penetrate
  std::uint32_t levels = 1;
  for (std::size_t j = 0; j < m; ++j) {
    std::uint32_t level = 0;
    for (double cell = min_reach; cell < reach[j] && level < 40; cell *= 2.0) ++level;
    faces[j].level = level;
    levels = std::max(levels, level + 1);
  }
  std::vector<double> inv_cell(levels);
  for (std::uint32_t l = 0; l < levels; ++l) inv_cell[l] = 1.0 / (min_reach * std::ldexp(1.0, static_cast<int>(l)));

  // Per body, the box its faces can reach: most slaves (a plate's far faces, the back of an
  // impactor) are outside their partners' boxes and need no grid lookup at all. (Before the sort:
  // reach[] is in input order.)
  std::vector<std::array<double, 6>> body_box(nb, {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL});
  for (std::size_t j = 0; j < m; ++j) {
    std::array<double, 6>& box = body_box[body_index(segments[j].body)];
    for (int a = 0; a < 3; ++a) {
      box[a] = std::min(box[a], faces[j].patch.a0[a] - reach[j]);
      box[3 + a] = std::max(box[3 + a], faces[j].patch.a0[a] + reach[j]);
    }
  }
  const auto inside = [](const std::array<double, 6>& box, const double* x) {
    return x[0] >= box[0] && x[1] >= box[1] && x[2] >= box[2] && x[0] <= box[3] && x[1] <= box[4] &&
           x[2] <= box[5];
  };

  // The faces sorted by body, level and cell: a slave searches only its partner bodies' faces, and the
  // candidates of one stencil row are contiguous in memory.
  for (Face& f : faces) {
    const double* c = f.patch.a0;
    const double inv = inv_cell[f.level];
    f.key = cell_key(cell_coordinate(c[0], lo[0], inv), cell_coordinate(c[1], lo[1], inv),
                     cell_coordinate(c[2], lo[2], inv));
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    if (a.body != b.body) return a.body < b.body;
    return a.level != b.level ? a.level < b.level : a.key < b.key;
  });
  std::vector<std::uint64_t> keys(m);
  std::vector<std::size_t> start(nb * levels + 1, 0);  // of (body, level) runs
  for (std::size_t k = 0; k < m; ++k) {
    keys[k] = faces[k].key;
    ++start[faces[k].body * levels + faces[k].level + 1];
  }
  for (std::size_t r = 0; r < nb * levels; ++r) start[r + 1] += start[r];
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < slaves.size(); ++i) {
    const Slave& slave = slaves[i];
    const double* s = slave.x;
    candidates.clear();
    bool near_any = false;
    for (const std::uint32_t b : partners[body_index(slave.body)]) near_any = near_any || inside(body_box[b], s);
    if (!near_any) continue;
    for (std::uint32_t l = 0; l < levels; ++l) {
      const std::int64_t ix = cell_coordinate(s[0], lo[0], inv_cell[l]);
      const std::int64_t iy = cell_coordinate(s[1], lo[1], inv_cell[l]);
      const std::int64_t iz = cell_coordinate(s[2], lo[2], inv_cell[l]);
      for (const std::uint32_t b : partners[body_index(slave.body)]) {
        if (!inside(body_box[b], s)) continue;
        const auto begin = keys.begin() + static_cast<std::ptrdiff_t>(start[b * levels + l]);
        const auto end = keys.begin() + static_cast<std::ptrdiff_t>(start[b * levels + l + 1]);
        if (begin == end) continue;
        for (std::int64_t z = std::max<std::int64_t>(iz - 1, 0); z <= std::min(iz + 1, kMaxCell); ++z)
          for (std::int64_t y = std::max<std::int64_t>(iy - 1, 0); y <= std::min(iy + 1, kMaxCell); ++y) {
            const std::uint64_t first = cell_key(std::max<std::int64_t>(ix - 1, 0), y, z);
            const std::uint64_t last = cell_key(std::min(ix + 1, kMaxCell), y, z);
            for (auto it = std::lower_bound(begin, end, first); it != end && *it <= last; ++it)
              consider(faces[static_cast<std::size_t>(it - keys.begin())], slave, segments, candidates);
          }
      }
    }
    if (candidates.empty()) continue;
    double n[3];
    const Candidate& best = candidates[choose_nearest(candidates, segments, n)];
    const Segment& g = segments[best.segment];
    const Projection& p = best.projection;
    const double d[3] = {s[0] - p.r[0], s[1] - p.r[1], s[2] - p.r[2]};
    const double normal_distance = dot3(n, d);  // l of 4.2.2, before the radius
    if (!(normal_distance < slave.radius && normal_distance > -g.depth)) continue;

    ContactHit hit;
    hit.slave = i;
    hit.segment = best.segment;
    hit.xi = p.xi;
    hit.eta = p.eta;
    for (int c = 0; c < 3; ++c) {
      hit.point[c] = p.r[c];
      hit.normal[c] = n[c];
    }
    hit.gap = normal_distance - slave.radius;
    // 4.2.8 (SOFT=2): scaled by the reduced mass of slave and segment, the spring's frequency is
    // sqrt(k / m*) = sqrt(0.5 f_sf) / dt_c whatever the materials, inside the explicit stability
    // limit 2 / dt_c for f_sf < 8.
    const PenaltySettings ps = settings(slave.body, g.body);
    const double mass_sum = slave.mass + g.mass;
    const double m_star = mass_sum > 0.0 ? slave.mass * g.mass / mass_sum : 0.0;
    hit.stiffness = 0.5 * ps.penalty_scale * m_star / (dt_c * dt_c);
    // Viscous damping, a fraction of the critical 2 sqrt(k m*) (4.2.12), on the relative normal
    // velocity of the slave and the contact point (negative when approaching).
    const std::array<double, 4> phi = segment_shape_functions(p.xi, p.eta);
    double relative_v[3];
    for (int c = 0; c < 3; ++c) {
      relative_v[c] = slave.v[c];
      for (int k = 0; k < 4; ++k) relative_v[c] -= phi[k] * g.v[3 * k + c];
    }
    const double vn = dot3(n, relative_v);
    const double damping = ps.damping * 2.0 * std::sqrt(hit.stiffness * m_star);
    // The spring acts on the depth the slave can have reached by approaching: a penalty force k gap
    // on a slave found deep at once would push the bodies apart with energy the spring never took.
    // Without this the sphere-plate deck's undamped contact gave 150 J by 50 us; 22 of the first 1600
    // engagements on a rank (depth > 1.5 v_n dt_c) carried 12 J.
    hit.penetration = std::min(-hit.gap, slave.engaged_depth + std::max(0.0, -vn) * dt_c);
    // 4.2.3 plus the dashpot; contact pushes the bodies apart and never pulls them together.
    hit.normal_force = std::max(0.0, hit.stiffness * hit.penetration - damping * vn);
    for (int c = 0; c < 3; ++c) hit.force[c] = hit.normal_force * n[c];
    // Coulomb friction as an elastic stick spring with slip (as LS-DYNA's penalty friction): the
    // slave's elastic tangential displacement u_e, turned into the face's tangent plane, grows by the
    // relative sliding v_t dt of the step; the trial force -k u_e is the friction while below
    // mu f_n, and slides on the Coulomb cone at mu f_n beyond it (u_e then shrinks onto the cone).
    // Kept as a displacement, not a force, the spring stays passive when k falls with a growing dt_c.
    // A plain "mu f_n capped by what stops the node in a step" lets each surface node stick and slip
    // against its own elements: two sliding blocks then felt 5-50 % of mu f_n.
    if (ps.friction > 0.0 && hit.normal_force > 0.0) {
      double u[3], vt[3];
      const double un = dot3(slave.stick, n), length = std::sqrt(dot3(slave.stick, slave.stick));
      for (int c = 0; c < 3; ++c) u[c] = slave.stick[c] - un * n[c];
      const double projected = std::sqrt(dot3(u, u));
      for (int c = 0; c < 3; ++c) {
        if (projected > 0.0) u[c] *= length / projected;
        vt[c] = relative_v[c] - vn * n[c];
        u[c] += vt[c] * dt;
      }
      const double reach = ps.friction * hit.normal_force / hit.stiffness;  // |u_e| on the cone
      const double size = std::sqrt(dot3(u, u));
      if (size > reach)
        for (double& uc : u) uc *= reach / size;
      for (int c = 0; c < 3; ++c) {
        hit.stick[c] = u[c];
        hit.force[c] -= hit.stiffness * u[c];
      }
    }
    hit.energy = 0.5 * hit.stiffness * hit.penetration * hit.penetration;
    hits.push_back(hit);
  }
  return hits;
}

// 4.2.4 writes the master force as phi_j f_S in magnitude; as a reaction it is opposite to the force on
// the slave, so that the contact conserves momentum (the phi_j sum to 1) and, when s - r is along the
// normal, angular momentum (the phi_j x_j sum to r).
void add_segment_reactions(const ContactHit& hit, double out[12]) {
  const std::array<double, 4> phi = segment_shape_functions(hit.xi, hit.eta);
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) out[3 * k + c] -= phi[k] * hit.force[c];
}

}  // namespace hvi::contact

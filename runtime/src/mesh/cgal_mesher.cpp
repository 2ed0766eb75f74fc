// The only translation unit that includes CGAL: Mesh_3 (sequential, and TBB-parallel for
// the unreproducible mode) and the Polygon_mesh_processing checks. Compiling it takes about
// two minutes and 3 GB, so it stays small and stable.

// Mesh_3 would test every dual segment for a crossing and then search it again: with this
// the one search answers both.
#define CGAL_MESH_3_NO_LONGER_CALLS_DO_INTERSECT_3
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <tbb/task_arena.h>

#include <chrono>
#include <unordered_map>

#include "reef/mesh/mesher.hpp"

namespace reef {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;
using Point3 = K::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
template <typename Concurrency>
using Tr = typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, Concurrency>::type;
template <typename Concurrency>
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr<Concurrency>>;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
namespace params = CGAL::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

struct SizeField {
  using FT = K::FT;
  using Point_3 = Point3;
  using Index = Domain::Index;
  const SizingFunction* sizing;
  K::FT operator()(const Point3& p, int, const Index&) const { return (*sizing)(vec3{p.x(), p.y(), p.z()}); }
};

// The function as CGAL calls it.
class Field {
 public:
  explicit Field(const ImplicitFunction& f) : f_(f) {}
  double operator()(const Point3& p) const { return f_(vec3{p.x(), p.y(), p.z()}); }

 private:
  const ImplicitFunction& f_;
};

// Mesh_3 finds the surface from random rays out of the bounding sphere's centre and can
// miss a piece those rays never cross: the seeds add a crossing on every piece. It also
// searches each dual segment for the surface; bisection to the error bound costs about
// ten field values, the Illinois search below about half as many.
class SeededDomain : public Domain {
 public:
  SeededDomain(const Domain& base, const Field& field, const MesherSettings& settings)
      : Domain(base), field_(field), settings_(settings) {
    const auto& box = bounding_box();
    tolerance_ = std::sqrt(CGAL::to_double(CGAL::squared_distance(box.min(), box.max()))) * settings.relative_error / 2.0;
  }

  struct Construct_initial_points {
    const SeededDomain& domain;
    template <typename OutputIterator>
    OutputIterator operator()(OutputIterator pts, const int n = 20) const {
      const auto intersect = domain.construct_intersection_object();
      for (const auto& [a, b] : domain.settings_.seeds) {
        const auto x = intersect(K::Segment_3(Point3(a.x, a.y, a.z), Point3(b.x, b.y, b.z)));
        if (std::get<2>(x) != 0) *pts++ = std::make_pair(std::get<0>(x), std::get<1>(x));
      }
      return domain.Domain::construct_initial_points_object()(pts, n);
    }
  };
  Construct_initial_points construct_initial_points_object() const { return {*this}; }

  struct Construct_intersection {
    const SeededDomain& domain;
    Intersection operator()(const K::Segment_3& s) const { return domain.search(s.source(), s.target()); }
    Intersection operator()(const K::Ray_3& r) const { return clipped(r); }
    Intersection operator()(const K::Line_3& l) const { return clipped(l); }

   private:
    template <typename Query>
    Intersection clipped(const Query& q) const {
      const auto c = CGAL::intersection(q, domain.bounding_box());
      if (c)
        if (const K::Segment_3* s = boost::get<K::Segment_3>(&*c)) return domain.search(s->source(), s->target());
      return Intersection();
    }
  };
  Construct_intersection construct_intersection_object() const { return {*this}; }

 private:
  Intersection search(const Point3& a, const Point3& b) const {
    if (settings_.oracle == IntersectionOracle::bisection)
      return Domain::construct_intersection_object()(K::Segment_3(a, b));
    double f0 = field_(a), f1 = field_(b);
    const int label_a = f0 < 0 ? 1 : 0, label_b = f1 < 0 ? 1 : 0;
    if (label_a == label_b) return Intersection();
    const K::Vector_3 d = b - a;
    const double length = std::sqrt(CGAL::to_double(d.squared_length()));
    const double tol = tolerance_ / length;  // the bracket width, in segment units, to stop at
    auto at = [&](double t) { return a + t * d; };
    double t0 = 0.0, t1 = 1.0;
    int kept = -1;            // which end the last step kept, for the Illinois halving
    double width_before = 2;  // the bracket two steps ago: bisect when it shrank too little
    double width_last = 1;
    for (int step = 0; step < 200 && t1 - t0 >= tol; ++step) {
      const double w = t1 - t0;
      double t = w > 0.5 * width_before ? 0.5 * (t0 + t1) : t0 - f0 * w / (f1 - f0);
      t = std::clamp(t, t0 + 0.25 * tol, t1 - 0.25 * tol);
      const double slope = (f1 - f0) / w;
      double ft = field_(at(t));
      const bool left = (ft < 0) == (f0 < 0);  // the root lies between t and t1
      if (left) {
        t0 = t;
        f0 = ft;
        if (kept == 0) f1 *= 0.5;
        kept = 0;
      } else {
        t1 = t;
        f1 = ft;
        if (kept == 1) f0 *= 0.5;
        kept = 1;
      }
      width_before = width_last;
      width_last = w;
      // Close to the root, one probe a little past it closes the bracket at once.
      if (t1 - t0 >= tol && std::abs(ft) < 0.25 * tol * std::abs(slope)) {
        const double probe = left ? std::min(t + 0.5 * tol, t1) : std::max(t - 0.5 * tol, t0);
        const double fp = field_(at(probe));
        if ((fp < 0) == (f0 < 0)) t0 = probe, f0 = fp;
        else t1 = probe, f1 = fp;
      }
    }
    return Intersection(at(0.5 * (t0 + t1)), index_from_surface_patch_index(make_surface_index(label_a, label_b)), 2);
  }

  const Field& field_;
  const MesherSettings& settings_;
  double tolerance_ = 0.0;  // CGAL's own bound: half the bracket the bisection stops at
};

// The facets as they are in the complex, each turned to face out of the inside cell
// (CGAL's own rule in facets_in_complex_3_to_triangle_soup), with nothing repaired: a
// non-manifold vertex or edge stays visible to the check, and no polygon soup is oriented
// or converted, which took a tenth of the whole time at the final preset.
template <typename Complex>
Mesh facets_of(const Complex& c3t3) {
  Mesh mesh;
  std::unordered_map<typename Complex::Vertex_handle, std::uint32_t> index;
  index.reserve(c3t3.number_of_facets_in_complex());
  mesh.triangles.reserve(c3t3.number_of_facets_in_complex());
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto cell = f->first;
    const int side = f->second;
    std::array<std::uint32_t, 3> tri{};
    for (int i = 1; i < 4; ++i) {
      const auto v = cell->vertex((side + i) & 3);
      const auto [it, added] = index.try_emplace(v, static_cast<std::uint32_t>(index.size()));
      if (added) {
        const Point3& p = v->point().point();
        mesh.positions.push_back({p.x(), p.y(), p.z()});
      }
      tri[i - 1] = it->second;
    }
    if ((c3t3.subdomain_index(cell) > c3t3.subdomain_index(cell->neighbor(side))) == (side % 2 == 1))
      std::swap(tri[0], tri[1]);
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

template <typename Concurrency>
CGAL::Mesh_criteria_3<Tr<Concurrency>> criteria_for(const SizingFunction& sizing, const MesherSettings& s) {
  using Criteria = CGAL::Mesh_criteria_3<Tr<Concurrency>>;
  if (sizing)
    return Criteria(params::facet_angle = s.facet_angle, params::facet_size = SizeField{&sizing},
                    params::facet_distance = s.facet_distance);
  return Criteria(params::facet_angle = s.facet_angle, params::facet_size = s.facet_size,
                  params::facet_distance = s.facet_distance);
}

// Mesh_3's manifold mode keeps manifold bookkeeping through the whole refinement, a fifth
// to a third of its time here, though it refines nothing more until the facet criteria
// are met. Deferred, it refines to the criteria alone, and only where the facets are then
// not a manifold goes on from there in manifold mode. At final the 72 anemone needs no
// second pass, and its mesh is byte for byte the one manifold mode makes.
template <typename Concurrency>
MesherOutput mesh_with(const SeededDomain& domain, const SizingFunction& sizing, const MesherSettings& s) {
  const auto criteria = criteria_for<Concurrency>(sizing, s);
  MesherOutput out;
  double extract_seconds = 0.0;
  const auto extract = [&](const C3t3<Concurrency>& c3t3) {
    const auto t0 = std::chrono::steady_clock::now();
    out.mesh = facets_of(c3t3);
    out.raw = check_topology(out.mesh.positions.size(), out.mesh.triangles, true);
    extract_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto start = std::chrono::steady_clock::now();
  C3t3<Concurrency> c3t3 = CGAL::make_mesh_3<C3t3<Concurrency>>(
      domain, criteria, params::no_perturb(), params::no_exude(), s.defer_manifold ? params::non_manifold() : params::manifold());
  extract(c3t3);
  if (s.defer_manifold && !out.raw.manifold()) {
    out.manifold_pass = true;
    CGAL::refine_mesh_3(c3t3, domain, criteria, params::no_perturb(), params::no_exude(), params::no_reset_c3t3(),
                        params::manifold());
    extract(c3t3);
  }
  out.check_seconds = extract_seconds;
  out.mesh_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - extract_seconds;
  return out;
}

}  // namespace

MesherOutput mesh_implicit_surface(const ImplicitFunction& function, const SizingFunction& sizing,
                                   const MesherSettings& s) {
  const Field field(function);
  const std::function<FT(const Point3&)> fn = [&field](const Point3& p) { return field(p); };
  CGAL::Random rng(s.seed);
  const SeededDomain domain(Domain::create_implicit_mesh_domain(
                                 fn, K::Sphere_3(Point3(s.centre.x, s.centre.y, s.centre.z), s.radius * s.radius),
                                 params::relative_error_bound = s.relative_error, params::p_rng = &rng),
                             field, s);
  if (!s.parallel) return mesh_with<CGAL::Sequential_tag>(domain, sizing, s);
  // An arena of its own, so the thread count holds for this mesh alone.
  tbb::task_arena arena(s.threads > 0 ? static_cast<int>(s.threads) : tbb::task_arena::automatic);
  return arena.execute([&] { return mesh_with<CGAL::Parallel_tag>(domain, sizing, s); });
}

bool self_intersects(std::span<const vec3> positions, std::span<const std::array<std::uint32_t, 3>> triangles) {
  SurfaceMesh sm;
  using Size = SurfaceMesh::size_type;
  sm.reserve(static_cast<Size>(positions.size()), static_cast<Size>(3 * triangles.size() / 2), static_cast<Size>(triangles.size()));
  for (const vec3& p : positions) sm.add_vertex(Point3(p.x, p.y, p.z));
  for (const auto& t : triangles)
    if (sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]), SurfaceMesh::Vertex_index(t[2])) ==
        SurfaceMesh::null_face())
      return true;  // not even a manifold: the other checks say why
  return !sm.is_empty() && PMP::does_self_intersect(sm);
}

}  // namespace reef

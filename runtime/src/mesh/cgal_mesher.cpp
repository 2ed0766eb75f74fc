// The only translation unit that includes CGAL: Mesh_3 and the Polygon_mesh_processing
// checks. Compiling it takes about a minute and 3 GB, so it stays small and stable.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <chrono>
#include <unordered_map>

#include "reef/mesh/mesher.hpp"

namespace reef {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using FT = K::FT;
using Point3 = K::Point_3;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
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

// Mesh_3 finds the surface from random rays out of the bounding sphere's centre and can
// miss a piece those rays never cross: the seeds add a crossing on every piece.
class SeededDomain : public Domain {
 public:
  SeededDomain(const Domain& base, const std::vector<std::pair<vec3, vec3>>& seeds) : Domain(base), seeds_(seeds) {}

  struct Construct_initial_points {
    const SeededDomain& domain;
    template <typename OutputIterator>
    OutputIterator operator()(OutputIterator pts, const int n = 20) const {
      const auto intersect = domain.construct_intersection_object();
      for (const auto& [a, b] : domain.seeds_) {
        const auto x = intersect(K::Segment_3(Point3(a.x, a.y, a.z), Point3(b.x, b.y, b.z)));
        if (std::get<2>(x) != 0) *pts++ = std::make_pair(std::get<0>(x), std::get<1>(x));
      }
      return domain.Domain::construct_initial_points_object()(pts, n);
    }
  };
  Construct_initial_points construct_initial_points_object() const { return {*this}; }

 private:
  const std::vector<std::pair<vec3, vec3>>& seeds_;
};

C3t3 run_mesh_3(const SeededDomain& domain, const SizingFunction& sizing, const MesherSettings& s) {
  if (sizing) {
    Criteria criteria(params::facet_angle = s.facet_angle, params::facet_size = SizeField{&sizing},
                      params::facet_distance = s.facet_distance);
    return CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(), params::manifold());
  }
  Criteria criteria(params::facet_angle = s.facet_angle, params::facet_size = s.facet_size,
                    params::facet_distance = s.facet_distance);
  return CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude(), params::manifold());
}

}  // namespace

MesherOutput mesh_implicit_surface(const ImplicitFunction& function, const SizingFunction& sizing,
                                   const MesherSettings& s) {
  const std::function<FT(const Point3&)> fn = [&function](const Point3& p) {
    return function(vec3{p.x(), p.y(), p.z()});
  };
  CGAL::Random rng(s.seed);
  const SeededDomain domain(Domain::create_implicit_mesh_domain(
                                 fn, K::Sphere_3(Point3(s.centre.x, s.centre.y, s.centre.z), s.radius * s.radius),
                                 params::relative_error_bound = s.relative_error, params::p_rng = &rng),
                             s.seeds);
  const auto start = std::chrono::steady_clock::now();
  const C3t3 c3t3 = run_mesh_3(domain, sizing, s);
  const auto meshed = std::chrono::steady_clock::now();

  MesherOutput out;
  out.mesh_seconds = std::chrono::duration<double>(meshed - start).count();
  // Raw facets, indexed in the complex's own order, before orient_polygon_soup can split
  // a non-manifold vertex and hide it.
  {
    std::unordered_map<Tr::Vertex_handle, std::uint32_t> index;
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
      std::array<std::uint32_t, 3> tri{};
      for (int j = 0, k = 0; j < 4; ++j) {
        if (j == f->second) continue;
        const auto v = f->first->vertex(j);
        auto it = index.try_emplace(v, static_cast<std::uint32_t>(index.size())).first;
        tri[k++] = it->second;
      }
      faces.push_back(tri);
    }
    out.raw_vertices = index.size();
    out.raw = check_topology(index.size(), faces, false);
  }

  SurfaceMesh sm;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, sm);
  out.closed = CGAL::is_closed(sm);
  if (out.closed && !sm.is_empty()) {
    if (!PMP::is_outward_oriented(sm)) PMP::reverse_face_orientations(sm);
    out.outward = PMP::is_outward_oriented(sm);
  }
  out.self_intersecting = !sm.is_empty() && PMP::does_self_intersect(sm);
  auto fcc = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:cc", 0).first;
  out.components = sm.is_empty() ? 0 : PMP::connected_components(sm, fcc);

  std::vector<std::uint32_t> remap(sm.number_of_vertices() + sm.number_of_removed_vertices(), 0);
  out.mesh.positions.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    remap[v.idx()] = static_cast<std::uint32_t>(out.mesh.positions.size());
    const Point3& p = sm.point(v);
    out.mesh.positions.push_back({p.x(), p.y(), p.z()});
  }
  out.mesh.triangles.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) tri[k] = remap[v.idx()];
      ++k;
    }
    if (k == 3) out.mesh.triangles.push_back(tri);
  }
  out.check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - meshed).count();
  return out;
}

}  // namespace reef

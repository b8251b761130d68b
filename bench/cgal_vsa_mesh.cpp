#include "cgal_vsa_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_shape_approximation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <array>
#include <iterator>
#include <vector>

namespace bench {

hvsa::Mesh cgal_vsa_mesh(const std::string& path, int k) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using VertexPointMap = boost::property_map<SurfaceMesh, boost::vertex_point_t>::type;
  using Approximation = CGAL::Variational_shape_approximation<SurfaceMesh, VertexPointMap>;
  namespace VSA = CGAL::Surface_mesh_approximation;

  SurfaceMesh sm;
  if (!CGAL::IO::read_polygon_mesh(path, sm) || sm.is_empty()) return {};
  VertexPointMap vpm = get(boost::vertex_point, sm);
  Approximation::Error_metric metric(sm, vpm);
  Approximation approx(sm, vpm, metric);
  approx.initialize_seeds(CGAL::parameters::seeding_method(VSA::INCREMENTAL)
                              .max_number_of_proxies(static_cast<std::size_t>(k)));
  approx.run_to_convergence(0.1);
  approx.extract_mesh(CGAL::parameters::default_values());
  std::vector<Kernel::Point_3> anchors;
  std::vector<std::array<std::size_t, 3>> triangles;
  approx.output(CGAL::parameters::anchors(std::back_inserter(anchors))
                    .triangles(std::back_inserter(triangles)));
  hvsa::Mesh out;
  for (const auto& p : anchors)
    out.positions.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  for (const auto& t : triangles) out.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
  return out;
}

}  // namespace bench

// Interface faces graded toward the poles like the shell :
// with Mesh/Pole grading equal to Imperfection/Pole grading (0.6) and twice
// as many faces as shell elements, every shell element has exactly two
// fluid faces; the uniform faces give the pole element 0.8 faces (less than
// one, where the dimple is). The faces still cover the half circle, and the
// pulsating sphere (radial flow, exact solution) is as accurate on the
// graded mesh as on the uniform one.

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>

#include <mbshell/flow/analytic_solutions.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/interface_postprocessing.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/time/prescribed_flow.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "../tests.h"
#include "flow_tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  struct FaceCount
  {
    double min_per_element = 1e300, max_per_element = 0., total_angle = 0.;
  };

  /// Fluid faces per shell element along the interface: a face from theta_a
  /// to theta_b spans the labels xi(theta_a)..xi(theta_b) of the shell.
  FaceCount
  faces_per_element(const flow::ExteriorMeshParameters    &mesh,
                    const shell::ReferenceShapeParameters &labels,
                    const unsigned int                     shell_elements)
  {
    parallel::distributed::Triangulation<2> tria(MPI_COMM_SELF);
    flow::make_exterior_mesh(tria, mesh);
    FaceCount c;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            face->boundary_id() == flow::boundary::interface)
          {
            const Point<2> a = face->vertex(0), b = face->vertex(1);
            const double   ta = std::atan2(a[0], a[1]);
            const double   tb = std::atan2(b[0], b[1]);
            const double   dxi =
              std::abs(labels.xi_of_theta(tb) - labels.xi_of_theta(ta));
            const double per_element = 1. / (shell_elements * dxi);
            c.min_per_element        = std::min(c.min_per_element, per_element);
            c.max_per_element        = std::max(c.max_per_element, per_element);
            c.total_angle += std::abs(tb - ta);
          }
    return c;
  }

  double
  pulsating_sphere_error(const double pole_grading)
  {
    auto mesh         = polar_mesh(5., 0.1, 1.3, 16, 0);
    mesh.pole_grading = pole_grading;
    flow::FlowParameters fp;
    fp.Re        = 10.;
    fp.far_field = flow::FarFieldCondition::traction;
    const flow::PulsatingSphere motion(0.1);
    time::PrescribedFlow        run(
      mesh,
      fp,
      fixed_steps(2e-3),
      motion,
      [](double) { return 0.; },
      MPI_COMM_WORLD);
    run.solver->set_initial_velocity(flow::PulsatingSphereSolution(
      motion, fp.Re, mesh.outer_radius, 0., fp.far_field, 0.));
    run.solver->run(0.1, [](const time::StepReport &) {});
    return flow::flow_errors(run.solver->navier_stokes(),
                             run.solver->solution(),
                             flow::PulsatingSphereSolution(motion,
                                                           fp.Re,
                                                           mesh.outer_radius,
                                                           0.,
                                                           fp.far_field,
                                                           run.solver->time()))
      .velocity_L2;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Face counts are geometry (round-off); the flow errors to 1e-5.
  std::ofstream                         out = golden_output(1e-5, 1e-12);
  const shell::ReferenceShapeParameters labels; // pole grading 0.6
  auto            mesh    = polar_mesh(15., 0.03, 1.2, 64, 0);
  const FaceCount uniform = faces_per_element(mesh, labels, 32);
  mesh.pole_grading       = labels.pole_grading;
  const FaceCount graded  = faces_per_element(mesh, labels, 32);
  out << "32 shell elements (pole grading 0.6), 64 interface faces:"
      << std::endl
      << "uniform faces: faces per element " << uniform.min_per_element
      << " .. " << uniform.max_per_element << ", angle covered "
      << uniform.total_angle << std::endl
      << "graded faces:  faces per element " << graded.min_per_element << " .. "
      << graded.max_per_element << ", angle covered " << graded.total_angle
      << std::endl;
  MBSHELL_CHECK(uniform.min_per_element < 1., "uniform faces at the pole");
  MBSHELL_CHECK(std::abs(graded.min_per_element - 2.) < 1e-9 &&
                  std::abs(graded.max_per_element - 2.) < 1e-9,
                "graded faces per element");
  MBSHELL_CHECK(std::abs(graded.total_angle - M_PI) < 1e-12, "angle");

  const double e_uniform = pulsating_sphere_error(0.);
  const double e_graded  = pulsating_sphere_error(0.6);
  out << "pulsating sphere (a = 0.1, 16 faces, t = 0.1): velocity L2 error "
      << e_uniform << " uniform, " << e_graded << " graded" << std::endl;
  MBSHELL_CHECK(e_graded < 2. * e_uniform, "graded mesh less accurate");
}

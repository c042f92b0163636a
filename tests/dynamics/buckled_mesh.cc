// The liquid mesh through buckling: the static shapes of the
// north-dimple branch of Case I and Case II, from the stress-free state past
// the snap (dimple inverted) down to V/V0 = 0.5, imposed on the mesh of the
// dimpled studies (64 faces graded like the shell, first cell 0.03 R0,
// growth 1.2, R_inf = 15 R0) by each mesh motion. Reported per shape: min
// det(dx/dX), the maximum cell aspect ratio and the maximum distortion
// (aspect ratio of dx/dX). The Winslow motion must keep every cell valid
// with min det >= 0.2 on every shape; where the Laplace extension folds is
// reported. First, the Winslow stress and tangent are checked against
// finite differences of the functional.

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/shell_coupling.h>
#include <mbshell/flow/winslow.h>
#include <mbshell/shell/shape_modes.h>
#include <mbshell/statics/continuation.h>
#include <mbshell/statics/static_scene.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "../tests.h"

using namespace mbshell;
using namespace dealii;

namespace
{
  /// Largest relative error of the analytic derivatives of W against
  /// central differences at a sheared, stretched F.
  double
  winslow_derivative_error()
  {
    Tensor<2, 2> F, G;
    F[0][0] = 1.3, F[0][1] = 0.4, F[1][0] = -0.2, F[1][1] = 0.7;
    G[0][0] = 0.3, G[0][1] = -0.5, G[1][0] = 0.8, G[1][1] = 0.1;
    const double h     = 1e-6;
    double       error = std::abs((flow::winslow::energy_density(F + h * G) -
                             flow::winslow::energy_density(F - h * G)) /
                              (2. * h) -
                            scalar_product(flow::winslow::stress(F), G)) /
                   flow::winslow::stress(F).norm();
    const Tensor<2, 2> fd =
      (flow::winslow::stress(F + h * G) - flow::winslow::stress(F - h * G)) /
      (2. * h);
    const Tensor<2, 2> exact = flow::winslow::stress_derivative(F, G);
    error = std::max(error, (fd - exact).norm() / exact.norm());
    return error;
  }

  struct Worst
  {
    double min_det = 1., max_aspect = 1., max_distortion = 1., V_at_min = 1.;
    double first_fold_V = 0.; // V/V0 of the first folded shape (0: none)
    double seconds      = 0.;
  };

  /// z of the north pole (xi = 0) of the shell curve.
  double
  north_pole_z(const shell::BSplineCurve &curve, const Vector<double> &q)
  {
    return shell::BSplineCurve::evaluate_local(curve.gather(q, 0),
                                               0.,
                                               curve.element_length())
      .z;
  }

  PhysicalParameters
  case_parameters(const bool case_II)
  {
    PhysicalParameters p;
    if (case_II)
      {
        p.chi = 0.5;
        p.k_b = 1.852e-14;
      }
    return p;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // min det to 2 %, the checks exactly.
  std::ofstream out = golden_output(2e-2, 1e-3);

  const double fd_error = winslow_derivative_error();
  std::cout << "Winslow stress and tangent against central differences: "
            << fd_error << std::endl;
  out << "Winslow derivatives match finite differences (1e-7): "
      << (fd_error < 1e-7) << std::endl;
  MBSHELL_CHECK(fd_error < 1e-7, "Winslow derivatives " << fd_error);

  flow::ExteriorMeshParameters mesh_parameters;
  mesh_parameters.outer_radius    = 15.;
  mesh_parameters.interface_faces = 64;
  mesh_parameters.first_cell      = 0.03;
  mesh_parameters.growth          = 1.2;

  for (const bool case_II : {false, true})
    {
      const std::string               name = case_II ? "Case II" : "Case I";
      shell::ReferenceShapeParameters shape;
      shape.location = shell::ReferenceShapeParameters::Location::north;
      mesh_parameters.pole_grading = shape.pole_grading;
      const Scales                  sc(case_parameters(case_II));
      const shell::BSplineCurve     curve(32);
      const statics::StaticScene    scene(curve,
                                       sc,
                                       {shell::MooneyRivlin()},
                                       shape);
      statics::ContinuationSettings settings;
      settings.initial_step = 0.02;
      settings.max_step     = 0.02;
      const statics::Continuation cont(scene.problem, settings);
      statics::BranchLimits       limits;
      limits.V_ratio_min = 0.5;
      const statics::Branch branch =
        cont.follow(cont.start(scene.shape.q, 0.), limits);
      MBSHELL_CHECK(!branch.failed && cont.V_ratio(branch.points.back()) < 0.52,
                    name << " branch ended at V/V0 = "
                         << cont.V_ratio(branch.points.back()) << ": "
                         << branch.termination);
      // The snap: the first limit point (eps turns back).
      double snap_V = 0., snap_eps = 0.;
      for (const auto &c : branch.critical)
        if (c.type == "limit" && snap_V == 0.)
          {
            snap_V   = cont.V_ratio(c.point);
            snap_eps = c.point.eps;
          }
      std::cout << name << ": " << branch.points.size()
                << " static shapes to V/V0 = "
                << cont.V_ratio(branch.points.back())
                << ", snap at eps = " << snap_eps << ", V/V0 = " << snap_V
                << std::endl;
      out << name
          << ": branch reaches V/V0 < 0.52 past the snap: " << (snap_V > 0.)
          << std::endl;
      MBSHELL_CHECK(snap_V > 0., name << ": no limit point on the branch");

      const flow::ShellCoupling coupling(scene.model, shape, 1., sc.gamma);
      const flow::ShellMotion   motion(coupling, scene.shape.q);
      parallel::distributed::Triangulation<2> tria(MPI_COMM_WORLD);
      flow::make_exterior_mesh(tria, mesh_parameters);

      std::cout << std::setw(8) << "V/V0" << std::setw(9) << "eps"
                << std::setw(8) << "dz_pole";
      for (const std::string m : {"laplace", "winslow"})
        std::cout << std::setw(11) << (m + " det") << std::setw(9) << "aspect"
                  << std::setw(8) << "distort";
      std::cout << std::endl;

      std::map<flow::MeshMotionType, Worst>                             worst;
      std::map<flow::MeshMotionType, std::unique_ptr<flow::MeshMotion>> meshes;
      for (const auto type :
           {flow::MeshMotionType::laplace, flow::MeshMotionType::winslow})
        meshes[type] = flow::make_mesh_motion(tria, type);
      const double z_pole0 = north_pole_z(curve, scene.shape.q);
      for (unsigned int k = 0; k < branch.points.size(); ++k)
        {
          const auto  &p = branch.points[k];
          const double V = cont.V_ratio(p);
          const auto   d = [&](const Point<2> &X) {
            return motion.displacement(p.q, X);
          };
          std::ostringstream row;
          row << std::fixed << std::setprecision(4) << std::setw(8) << V
              << std::setw(9) << p.eps << std::setw(8)
              << north_pole_z(curve, p.q) - z_pole0;
          for (auto &[type, mesh] : meshes)
            {
              Timer timer;
              mesh->update(d, motion.shift(p.q));
              worst[type].seconds += timer.wall_time();
              const flow::MeshQuality m = mesh->quality();
              Worst                  &w = worst[type];
              if (m.min_jacobian_ratio < w.min_det)
                {
                  w.min_det  = m.min_jacobian_ratio;
                  w.V_at_min = V;
                }
              if (m.min_jacobian_ratio <= 0. && w.first_fold_V == 0.)
                w.first_fold_V = V;
              w.max_aspect     = std::max(w.max_aspect, m.max_aspect_ratio);
              w.max_distortion = std::max(w.max_distortion, m.max_distortion);
              row << std::setw(11) << m.min_jacobian_ratio << std::setw(9)
                  << std::setprecision(2) << m.max_aspect_ratio << std::setw(8)
                  << m.max_distortion << std::setprecision(4);
            }
          if (k % 5 == 0 || k + 1 == branch.points.size())
            std::cout << row.str() << std::endl;
        }
      for (const auto &[type, w] : worst)
        {
          const std::string m =
            selection_name(type, flow::FlowParameters::mesh_motion_names);
          std::cout << name << ", " << m << ": min det " << w.min_det
                    << " at V/V0 = " << w.V_at_min << ", max aspect ratio "
                    << w.max_aspect << ", max distortion " << w.max_distortion
                    << ", first fold at V/V0 = " << w.first_fold_V << ", "
                    << w.seconds << " s for " << branch.points.size()
                    << " updates" << std::endl;
        }
      const Worst &w = worst[flow::MeshMotionType::winslow];
      std::cout << name << ", winslow: "
                << meshes[flow::MeshMotionType::winslow]->newton_iterations()
                << " Newton iterations, "
                << meshes[flow::MeshMotionType::winslow]->factorisations()
                << " factorisations" << std::endl;
      out << name << ", winslow: min det = " << w.min_det << std::endl;
      out << name
          << ", winslow: no cell folds, min det >= 0.2: " << (w.min_det >= 0.2)
          << std::endl;
      MBSHELL_CHECK(w.min_det >= 0.2,
                    name << ": min det " << w.min_det << " at V/V0 "
                         << w.V_at_min);
    }
}

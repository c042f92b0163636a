#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/flow/exterior_mesh.h>

#include <cmath>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    void
    ExteriorMeshParameters::declare_parameters(ParameterHandler &prm)
    {
      const ExteriorMeshParameters d;
      prm.enter_subsection("Mesh");
      prm.declare_entry("Outer radius",
                        Patterns::Tools::to_string(d.outer_radius),
                        Patterns::Double(1.5, 1e4),
                        "Truncation radius R_inf in units of R0.");
      prm.declare_entry("First cell thickness",
                        Patterns::Tools::to_string(d.first_cell),
                        Patterns::Double(1e-5, 1.),
                        "Radial size of the cells at the bubble (units of R0); "
                        "the Stokes layer is sqrt(2/Re).");
      prm.declare_entry("Growth ratio",
                        Patterns::Tools::to_string(d.growth),
                        Patterns::Double(1., 2.),
                        "Ratio of the radial sizes of neighbouring cells.");
      prm.declare_entry("Interface faces",
                        Patterns::Tools::to_string(d.interface_faces),
                        Patterns::Integer(2, 4096),
                        "Cells along the bubble from pole to pole (before "
                        "refinement), uniform in the polar angle.");
      prm.declare_entry("Global refinements",
                        Patterns::Tools::to_string(d.refinements),
                        Patterns::Integer(0, 10),
                        "Each halves every cell in both directions.");
      prm.leave_subsection();
    }

    void
    ExteriorMeshParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      outer_radius    = prm.get_double("Outer radius");
      first_cell      = prm.get_double("First cell thickness");
      growth          = prm.get_double("Growth ratio");
      interface_faces = prm.get_integer("Interface faces");
      refinements     = prm.get_integer("Global refinements");
      prm.leave_subsection();
      if (!(first_cell < outer_radius - 1.))
        throw BadParameter("Mesh/First cell thickness",
                           std::to_string(first_cell),
                           "a value below Outer radius - 1 = " +
                             std::to_string(outer_radius - 1.));
    }

    std::vector<double>
    radial_cell_sizes(const ExteriorMeshParameters &p)
    {
      const double        L = p.outer_radius - 1.;
      std::vector<double> h;
      double              sum = 0., next = p.first_cell;
      while (sum + 0.5 * next < L)
        {
          h.push_back(next);
          sum += next;
          next *= p.growth;
        }
      // Stretch all sizes by the same factor so that they fill [1, R_inf].
      for (double &x : h)
        x *= L / sum;
      return h;
    }

    void
    make_exterior_mesh(Triangulation<2, 2>          &tria,
                       const ExteriorMeshParameters &p)
    {
      // Reference coordinates (theta, r), so that the map to (x, z) keeps
      // the orientation; colorized: theta = 0 (id 0), theta = pi (1),
      // r = 1 (2), r = R_inf (3).
      const std::vector<double> h_theta(p.interface_faces,
                                        numbers::PI / p.interface_faces);
      Triangulation<2>          polar;
      GridGenerator::subdivided_hyper_rectangle(polar,
                                                {h_theta, radial_cell_sizes(p)},
                                                Point<2>(0., 1.),
                                                Point<2>(numbers::PI,
                                                         p.outer_radius),
                                                true);
      GridTools::transform(
        [](const Point<2> &tr) {
          // Exactly on the axis at theta = pi.
          const double x =
            (std::abs(tr[0] - numbers::PI) < 1e-12 ? 0. :
                                                     tr[1] * std::sin(tr[0]));
          return Point<2>(x, tr[1] * std::cos(tr[0]));
        },
        polar);
      const types::boundary_id new_id[4] = {boundary::axis,
                                            boundary::axis,
                                            boundary::interface,
                                            boundary::far_field};
      for (const auto &cell : polar.active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            face->set_boundary_id(new_id[face->boundary_id()]);
      tria.copy_triangulation(polar);
      tria.set_all_manifold_ids(0);
      tria.set_manifold(0, PolarManifold<2>(Point<2>()));
      tria.refine_global(p.refinements);
    }
  } // namespace flow
} // namespace mbshell

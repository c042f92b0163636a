#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/parameters.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/shell/reference_shape.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include <unistd.h>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    void
    ExteriorMeshParameters::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh");
      add_parameter(prm,
                    "Outer radius",
                    outer_radius,
                    "Truncation radius R_inf in units of R0.",
                    Patterns::Double(1.5, 1e4));
      add_parameter(prm,
                    "First cell thickness",
                    first_cell,
                    "Radial size of the cells at the bubble (units of R0); "
                    "the Stokes layer is sqrt(2/Re).",
                    Patterns::Double(1e-5, 1.));
      add_parameter(prm,
                    "Growth ratio",
                    growth,
                    "Ratio of the radial sizes of neighbouring cells.",
                    Patterns::Double(1., 2.));
      add_parameter(prm,
                    "Interface faces",
                    interface_faces,
                    "Cells along the bubble from pole to pole (before "
                    "refinement), uniform in the polar angle.",
                    Patterns::Integer(2, 4096));
      add_parameter(
        prm,
        "Pole grading",
        pole_grading,
        "c in theta(xi) = pi xi - (c/2) sin(2 pi xi) for the interface faces, "
        "uniform in xi: faces (1-c) pi/N wide at the poles and (1+c) pi/N at "
        "the equator. With the value of Imperfection/Pole grading every "
        "shell element has Interface faces / Number of elements faces; 0 is "
        "uniform in theta.",
        Patterns::Double(0., 0.8));
      add_parameter(prm,
                    "Global refinements",
                    refinements,
                    "Each halves every cell in both directions.",
                    Patterns::Integer(0, 10));
      prm.leave_subsection();
    }

    double
    estimated_cells(const ExteriorMeshParameters &p)
    {
      // The radial count of radial_cell_sizes() in closed form, so that
      // the estimate never allocates: n h (growth 1), else the n with
      // h (g^n - 1)/(g - 1) = L.
      const double L = p.outer_radius - 1., h = p.first_cell, g = p.growth;
      const double n_radial =
        std::max(1.,
                 std::round(g == 1. ?
                              L / h :
                              std::log1p(L * (g - 1.) / h) / std::log(g)));
      return n_radial * p.interface_faces * std::pow(4., p.refinements);
    }

    double
    estimated_memory_bytes(const ExteriorMeshParameters &p)
    {
      // Measured on the coupled solver (Q2-Q1, GMRES with a lagged direct
      // factorisation): 9-10 fluid unknowns per cell and 7-9 kB per
      // unknown from 5e3 to 8e4 unknowns (doc/failure-modes.md).
      return estimated_cells(p) * 9.5 * 10e3;
    }

    void
    ExteriorMeshParameters::check() const
    {
      if (!(first_cell < outer_radius - 1.))
        throw BadParameter("Mesh/First cell thickness",
                           format(first_cell),
                           "a value below Outer radius - 1 = " +
                             format(outer_radius - 1.));
    }

    void
    ExteriorMeshParameters::check_fits_in_memory() const
    {
      // Refuse a mesh that cannot fit before it is built (std::bad_alloc
      // after minutes names no parameter).
      const double memory = estimated_memory_bytes(*this);
      const double available =
        double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
      auto about = [](const double x) {
        std::ostringstream s;
        s << std::setprecision(3) << x;
        return s.str();
      };
      if (memory > available)
        throw BadParameter(
          "Mesh",
          "Outer radius = " + format(outer_radius) +
            ", First cell thickness = " + format(first_cell) +
            ", Growth ratio = " + format(growth) +
            ", Interface faces = " + std::to_string(interface_faces) +
            ", Global refinements = " + std::to_string(refinements),
          "a mesh that fits in memory: these give about " +
            about(estimated_cells(*this)) + " cells and need about " +
            about(memory / 1e9) + " GB, the machine has " +
            about(available / 1e9) + " GB");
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
      // Face widths uniform in xi of the graded polar angle theta(xi).
      const unsigned int  M = p.interface_faces;
      std::vector<double> h_theta(M, numbers::PI / M);
      if (p.pole_grading != 0.)
        for (unsigned int i = 0; i < M; ++i)
          h_theta[i] = shell::graded_polar_angle((i + 1.) / M, p.pole_grading) -
                       shell::graded_polar_angle(double(i) / M, p.pole_grading);
      Triangulation<2> polar;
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

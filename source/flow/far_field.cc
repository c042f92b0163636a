#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/grid/tria.h>

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/far_field.h>

#include <algorithm>

namespace mbshell
{
  namespace flow
  {
    FarField::FarField(const FarFieldCondition condition,
                       const double            outer_radius)
      : type(condition)
      , R_inf(outer_radius)
    {
    }

    FarFieldPressure
    FarField::pressure(const double               P_inf,
                       const std::vector<double> &w,
                       const std::vector<double> &old_volumes,
                       const bool                 volume_is_unknown,
                       const double               V1) const
    {
      FarFieldPressure result;
      result.pressure = P_inf;
      if (type != FarFieldCondition::potential_correction || w.empty())
        return result;
      const double scale       = 1. / (4. * dealii::numbers::PI * R_inf);
      double       Vdd_history = 0.;
      for (unsigned int i = 1; i < w.size(); ++i)
        Vdd_history += w[i] * old_volumes[i - 1];
      result.pressure += scale * Vdd_history;
      if (volume_is_unknown)
        result.volume_weight = scale * w[0];
      else
        result.pressure += scale * w[0] * V1;
      return result;
    }

    double
    outer_radius(const dealii::Triangulation<2, 2> &tria)
    {
      // A rank's cells may not reach the outer sphere.
      double R = 0.;
      for (const auto &cell : tria.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                cell->face(f)->boundary_id() == boundary::far_field)
              for (const unsigned int v : cell->face(f)->vertex_indices())
                R = std::max(R, cell->face(f)->vertex(v).norm());
      return dealii::Utilities::MPI::max(R, tria.get_communicator());
    }
  } // namespace flow
} // namespace mbshell

#ifndef mbshell_shell_shape_output_h
#define mbshell_shell_shape_output_h

#include <deal.II/lac/vector.h>

#include <mbshell/shell/shell_model.h>

#include <string>
#include <utility>
#include <vector>

namespace mbshell
{
  namespace shell
  {
    /**
     * Write one shell shape as basename.csv (x_um, z_um, stretches) and
     * basename.vtu (a polyline in the meridian plane, z about the volume
     * centroid, with the stretches and bending strains as point data).
     */
    void
    write_shape(const ShellModel             &model,
                const dealii::Vector<double> &q,
                const double                  length_um,
                const std::string            &basename);

    /// A ParaView collection of (parameter value, vtu file name).
    void
    write_pvd(const std::string                                 &filename,
              const std::vector<std::pair<double, std::string>> &records);
  } // namespace shell
} // namespace mbshell

#endif

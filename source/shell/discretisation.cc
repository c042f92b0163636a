#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/parameters.h>
#include <mbshell/shell/discretisation.h>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    void
    ShellDiscretisation::add_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Shell");
      add_parameter(prm,
                    "Number of elements",
                    n_elements,
                    "Cubic B-spline elements from pole to pole.",
                    Patterns::Integer(4, 1024));
      add_parameter(prm,
                    "Quadrature points per element",
                    n_quadrature,
                    "Gauss points per element.",
                    Patterns::Integer(3, 12));
      prm.leave_subsection();
    }

  } // namespace shell
} // namespace mbshell

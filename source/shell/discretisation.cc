#include <deal.II/base/parameter_handler.h>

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
      prm.add_parameter("Number of elements",
                        n_elements,
                        "Cubic B-spline elements from pole to pole.",
                        Patterns::Integer(4, 1024));
      prm.add_parameter("Quadrature points per element",
                        n_quadrature,
                        "Gauss points per element.",
                        Patterns::Integer(3, 12));
      prm.leave_subsection();
    }

  } // namespace shell
} // namespace mbshell

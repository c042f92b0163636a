#include <deal.II/base/parameter_handler.h>

#include <mbshell/shell/discretisation.h>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    void
    ShellDiscretisation::declare_parameters(ParameterHandler &prm)
    {
      const ShellDiscretisation d;
      prm.enter_subsection("Shell");
      prm.declare_entry("Number of elements",
                        Patterns::Tools::to_string(d.n_elements),
                        Patterns::Integer(4, 1024),
                        "Cubic B-spline elements from pole to pole.");
      prm.declare_entry("Quadrature points per element",
                        Patterns::Tools::to_string(d.n_quadrature),
                        Patterns::Integer(3, 12),
                        "Gauss points per element.");
      prm.leave_subsection();
    }

    void
    ShellDiscretisation::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Shell");
      n_elements   = prm.get_integer("Number of elements");
      n_quadrature = prm.get_integer("Quadrature points per element");
      prm.leave_subsection();
    }
  } // namespace shell
} // namespace mbshell

#ifndef mbshell_shell_discretisation_h
#define mbshell_shell_discretisation_h

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace shell
  {
    /// The Shell subsection: cubic B-spline elements and Gauss points.
    struct ShellDiscretisation
    {
      unsigned int n_elements   = 32;
      unsigned int n_quadrature = 5;

      /// The Shell subsection, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace shell
} // namespace mbshell

#endif

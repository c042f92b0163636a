#ifndef mbshell_statics_static_scene_h
#define mbshell_statics_static_scene_h

#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/contact_parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/shell/shell_model.h>
#include <mbshell/statics/static_problem.h>

namespace mbshell
{
  namespace statics
  {
    /**
     * One static case: the reference shape, the shell on it with the
     * material of the physical case and the shell laws, and the static
     * problem with the initial gas pressure from mass balance with the
     * reference sphere. With Contact/Self-contact = barrier the shell's
     * stored energy holds the contact barrier.
     */
    struct StaticScene
    {
      StaticScene(const shell::BSplineCurve             &curve,
                  const Scales                          &scales,
                  const shell::ShellLaws                &laws,
                  const shell::ReferenceShapeParameters &shape_parameters,
                  const unsigned int              n_quadrature_points = 5,
                  const shell::ContactParameters &contact             = {});

      StaticScene(const StaticScene &) = delete;
      StaticScene &
      operator=(const StaticScene &) = delete;

      const shell::ShellMaterial  material;
      const shell::ReferenceShape shape;
      /// The contact polygon of the Contact subsection, whatever its mode:
      /// the gaps the outputs report (min_distance()); nullptr for a shell
      /// without thickness (kb = 0).
      const std::shared_ptr<const shell::ContactBarrier> contact_geometry;
      const shell::ShellModel                            model;
      const StaticProblem problem; // refers to model
    };
  } // namespace statics
} // namespace mbshell

#endif

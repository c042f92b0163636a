#include <mbshell/statics/static_scene.h>

namespace mbshell
{
  namespace statics
  {
    StaticScene::StaticScene(
      const shell::BSplineCurve             &curve,
      const Scales                          &scales,
      const shell::MembraneLaw              &membrane,
      const shell::ReferenceShapeParameters &shape_parameters,
      const unsigned int                     n_quadrature_points)
      : material(shell::material_from_scales(scales, membrane))
      , shape(shell::make_reference_shape(curve, shape_parameters))
      , model(curve, material, shape.q, n_quadrature_points)
      , problem(model,
                scales.P_st,
                shape.initial_gas_pressure(scales.P_st,
                                           material.inv_We,
                                           scales.gamma),
                scales.gamma)
    {
    }
  } // namespace statics
} // namespace mbshell

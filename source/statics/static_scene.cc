#include <mbshell/statics/static_scene.h>

namespace mbshell
{
  namespace statics
  {
    namespace
    {
      shell::ShellModel
      with_contact(shell::ShellModel                            model,
                   std::shared_ptr<const shell::ContactBarrier> barrier)
      {
        model.set_contact(std::move(barrier));
        return model;
      }
    } // namespace

    StaticScene::StaticScene(
      const shell::BSplineCurve             &curve,
      const Scales                          &scales,
      const shell::ShellLaws                &laws,
      const shell::ReferenceShapeParameters &shape_parameters,
      const unsigned int                     n_quadrature_points,
      const shell::ContactParameters        &contact)
      : material(shell::material_from_scales(scales, laws))
      , shape(shell::make_reference_shape(curve, shape_parameters))
      , contact_geometry(contact.make_barrier(curve, shape.q, scales))
      , model(with_contact(
          shell::ShellModel(curve, material, shape.q, n_quadrature_points),
          contact.mode == shell::ContactParameters::Mode::barrier ?
            contact_geometry :
            nullptr))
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

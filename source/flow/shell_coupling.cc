#include <mbshell/flow/shell_coupling.h>

#include <cmath>
#include <map>

namespace mbshell
{
  namespace flow
  {
    using namespace dealii;

    ShellCoupling::ShellCoupling(const shell::ShellModel               &model,
                                 const shell::ReferenceShapeParameters &labels,
                                 const double                           P_G0,
                                 const double                           gamma)
      : model(model)
      , labels(labels)
      , P_G0(P_G0)
      , gamma(gamma)
    {
    }

    double
    ShellCoupling::label(const Point<2> &X) const
    {
      // x = r sin(theta), z = r cos(theta)
      return labels.xi_of_theta(std::atan2(std::max(X[0], 0.), X[1]));
    }

    std::vector<std::pair<unsigned int, double>>
    ShellCoupling::interface_weights(const Point<2>    &X,
                                     const unsigned int component) const
    {
      const auto  &curve = model.curve();
      unsigned int e;
      double       t;
      curve.locate(label(X), e, t);
      double N[4], dN[4], d2N[4];
      shell::BSplineCurve::basis(t, curve.element_length(), N, dN, d2N);
      const auto map = curve.local_map(e);
      // A coefficient reflected through a pole appears twice: sum.
      std::map<unsigned int, double> w;
      for (unsigned int a = 0; a < 4; ++a)
        {
          const auto &entry = map[4 * component + a];
          if (entry.sign != 0.)
            w[entry.index] += entry.sign * N[a];
        }
      std::vector<std::pair<unsigned int, double>> result;
      for (const auto &[j, value] : w)
        if (value != 0.)
          result.emplace_back(j, value);
      return result;
    }

    Tensor<1, 2>
    ShellCoupling::interface_displacement(const Vector<double> &q,
                                          const Point<2>       &X) const
    {
      const auto   p = model.curve().evaluate(q, label(X));
      Tensor<1, 2> d;
      d[0] = p.x - X[0];
      d[1] = p.z - X[1];
      return d;
    }

    double
    ShellCoupling::volume(const Vector<double> &q,
                          Vector<double>       *gradient) const
    {
      if (gradient)
        model.volume_derivatives(q, *gradient, nullptr);
      return model.volume(q);
    }

    double
    ShellCoupling::gas_pressure(const Vector<double> &q) const
    {
      return P_G0 * std::pow(model.reference_volume() / model.volume(q), gamma);
    }

    void
    ShellCoupling::extra_residual(const Vector<double> &q,
                                  const Vector<double> &qdot,
                                  const double          ambient_pressure,
                                  Vector<double>       &E,
                                  FullMatrix<double>   *dE_dq,
                                  FullMatrix<double>   *dE_dqdot) const
    {
      Vector<double>     R_visc, dV;
      FullMatrix<double> J_visc_q, d2V;
      model.internal_residual(q, E, dE_dq);
      model.viscous_residual(
        q, qdot, R_visc, dE_dq ? &J_visc_q : nullptr, dE_dqdot);
      model.volume_derivatives(q, dV, dE_dq ? &d2V : nullptr);
      const double V   = model.volume(q);
      const double P_G = gas_pressure(q);
      E += R_visc;
      E.add(ambient_pressure - P_G, dV);
      if (dE_dq)
        {
          dE_dq->add(1., J_visc_q);
          dE_dq->add(ambient_pressure - P_G, d2V);
          // dP_G/dV = -gamma P_G / V
          for (unsigned int i = 0; i < dV.size(); ++i)
            for (unsigned int j = 0; j < dV.size(); ++j)
              (*dE_dq)(i, j) += gamma * P_G / V * dV[i] * dV[j];
        }
    }
  } // namespace flow
} // namespace mbshell

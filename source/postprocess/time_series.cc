#include <mbshell/postprocess/time_series.h>
#include <mbshell/shell/shape_modes.h>

#include <cmath>

namespace mbshell
{
  namespace postprocess
  {
    BubbleState
    shape_state(const shell::ShellModel      &model,
                const dealii::Vector<double> &q,
                const double                  z_cm0)
    {
      BubbleState  s;
      const double V = model.volume(q);
      s.V_over_V0    = V / model.reference_volume();
      s.R_eq         = std::cbrt(3. * V / (4. * M_PI));
      s.z_cm         = model.centroid_z(q) - z_cm0;
      const auto a   = shell::shape_modes(model, q, 6);
      for (unsigned int n = 0; n < 7; ++n)
        s.a[n] = a[n];
      s.a[1] = s.z_cm;
      return s;
    }

    TimeSeriesWriter::TimeSeriesWriter(const std::string &filename,
                                       const Scales      &scales,
                                       const bool         append)
      : ScaledTableWriter(
          filename,
          "t,t_us,V_over_V0,P_G_Pa,R_eq_um,z_cm_um,a0,a1,a2,a3,a4,a5,a6,"
          "F_P,F_V,dt,newton_its,linear_its,min_det",
          scales,
          append)
    {
    }

    void
    TimeSeriesWriter::write(const BubbleState &s)
    {
      const double  um  = scales.length * 1e6;
      std::ostream &row = out.row();
      row << s.t << ',' << s.t * scales.time * 1e6 << ',' << s.V_over_V0 << ','
          << s.P_G * scales.pressure << ',' << s.R_eq * um << ','
          << s.z_cm * um;
      for (const double a : s.a)
        row << ',' << a;
      row << ',' << s.F_P << ',' << s.F_V << ',' << s.dt << ',' << s.newton_its
          << ',' << s.linear_its << ',' << s.min_det << '\n';
      out.end_row(); // an interrupted run keeps whole rows
    }
  } // namespace postprocess
} // namespace mbshell

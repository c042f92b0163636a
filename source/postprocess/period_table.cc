#include <mbshell/core/exceptions.h>
#include <mbshell/postprocess/period_table.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>

namespace mbshell
{
  namespace postprocess
  {
    namespace
    {
      /// Linear interpolation of the value v between the states a and b.
      double
      at(const BubbleState &a,
         const BubbleState &b,
         const double       t,
         double BubbleState::*v)
      {
        if (b.t == a.t)
          return b.*v;
        return a.*v + (b.*v - a.*v) * (t - a.t) / (b.t - a.t);
      }
    } // namespace

    PeriodStatistics::PeriodStatistics(const double period)
      : period(period)
    {
    }

    void
    PeriodStatistics::begin(const unsigned int index,
                            const double       t,
                            const double       z)
    {
      current         = PeriodSummary();
      current.index   = index;
      current.t_start = t;
      current.V_min   = std::numeric_limits<double>::max();
      current.V_max   = -std::numeric_limits<double>::max();
      current.a_min.fill(std::numeric_limits<double>::max());
      current.a_max.fill(-std::numeric_limits<double>::max());
      z_start = z;
    }

    void
    PeriodStatistics::fold(const BubbleState &s)
    {
      if (s.V_over_V0 < current.V_min)
        {
          current.V_min             = s.V_over_V0;
          current.t_max_compression = s.t;
        }
      current.V_max = std::max(current.V_max, s.V_over_V0);
      current.max_volume_mismatch =
        std::max(current.max_volume_mismatch, s.volume_mismatch);
      for (unsigned int n = 2; n <= 6; ++n)
        {
          current.a_min[n - 2] = std::min(current.a_min[n - 2], s.a[n]);
          current.a_max[n - 2] = std::max(current.a_max[n - 2], s.a[n]);
        }
    }

    void
    PeriodStatistics::integrate(const BubbleState &a,
                                const BubbleState &b,
                                const double       t0,
                                const double       t1)
    {
      // The sums of F dt; divided by the period when it closes.
      current.F_P_mean +=
        0.5 *
        (at(a, b, t0, &BubbleState::F_P) + at(a, b, t1, &BubbleState::F_P)) *
        (t1 - t0);
      current.F_V_mean +=
        0.5 *
        (at(a, b, t0, &BubbleState::F_V) + at(a, b, t1, &BubbleState::F_V)) *
        (t1 - t0);
    }

    std::vector<PeriodSummary>
    PeriodStatistics::add(const BubbleState &s)
    {
      std::vector<PeriodSummary> done;
      if (!started)
        {
          started = true;
          begin(1, s.t, s.z_cm);
          fold(s);
          previous = s;
          return done;
        }
      if (!(s.t > previous.t))
        throw SolverFailure("period statistics: states out of time order");
      const double tolerance = 1e-9 * period;
      double       t0        = previous.t;
      while (s.t >= current.t_start + period - tolerance)
        {
          const double t_end   = current.t_start + period;
          const bool   lands   = std::abs(s.t - t_end) <= tolerance;
          const double t_close = lands ? s.t : t_end;
          integrate(previous, s, t0, t_close);
          if (lands)
            fold(s);
          const double z_end = at(previous, s, t_close, &BubbleState::z_cm);
          current.t_end      = t_close;
          current.dz_cm      = z_end - z_start;
          current.F_P_mean /= (t_close - current.t_start);
          current.F_V_mean /= (t_close - current.t_start);
          done.push_back(current);
          begin(current.index + 1, t_close, z_end);
          t0 = t_close;
        }
      integrate(previous, s, t0, s.t);
      fold(s);
      previous = s;
      return done;
    }

    double
    mean_speed(const PeriodSummary &p, const Scales &scales)
    {
      return p.dz_cm * scales.length / ((p.t_end - p.t_start) * scales.time);
    }

    PeriodTableWriter::PeriodTableWriter(const std::string &filename,
                                         const Scales      &scales,
                                         const bool         append)
      : ScaledTableWriter(
          filename,
          "period,t_start_us,t_end_us,u_mean_m_per_s,dz_cm_um,F_P_mean,"
          "F_V_mean,V_min,V_max,a2_min,a2_max,a3_min,a3_max,a4_min,a4_max,"
          "a5_min,a5_max,a6_min,a6_max,t_max_compression_us,"
          "max_volume_mismatch",
          scales,
          append)
    {
    }

    void
    PeriodTableWriter::write(const PeriodSummary &p)
    {
      const double  us  = scales.time * 1e6;
      const double  u   = mean_speed(p, scales);
      std::ostream &row = out.row();
      row << p.index << ',' << p.t_start * us << ',' << p.t_end * us << ',' << u
          << ',' << p.dz_cm * scales.length * 1e6 << ',' << p.F_P_mean << ','
          << p.F_V_mean << ',' << p.V_min << ',' << p.V_max;
      for (unsigned int n = 0; n < 5; ++n)
        row << ',' << p.a_min[n] << ',' << p.a_max[n];
      row << ',' << p.t_max_compression * us << ',' << p.max_volume_mismatch
          << '\n';
      out.end_row();
    }
  } // namespace postprocess
} // namespace mbshell

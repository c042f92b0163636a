#include <mbshell/core/progress.h>

#include <iomanip>

namespace mbshell
{
  ProgressReport::ProgressReport(std::ostream &out,
                                 const double  t_end,
                                 const double  time_unit_us,
                                 const bool    test_mode)
    : out(out)
    , t_end(t_end)
    , time_unit_us(time_unit_us)
    , test_mode(test_mode)
    , start(std::chrono::steady_clock::now())
  {
  }

  void
  ProgressReport::restart_at(const double t)
  {
    t_start = t;
    start   = std::chrono::steady_clock::now();
  }

  void
  ProgressReport::line(const double t) const
  {
    const double fraction  = t / t_end;
    const auto   flags     = out.flags();
    const auto   precision = out.precision();
    out << std::fixed << std::setprecision(1) << std::setw(6) << 100. * fraction
        << " %  t = " << std::setprecision(4) << std::setw(9) << t << " ("
        << std::setw(9) << t * time_unit_us << " us)";
    if (!test_mode)
      {
        const double wall = std::chrono::duration<double>(
                              std::chrono::steady_clock::now() - start)
                              .count();
        const double eta =
          t > t_start ? wall * (t_end - t) / (t - t_start) : 0.;
        out << std::setprecision(1) << "  wall " << wall << " s  ETA " << eta
            << " s";
      }
    out << std::endl;
    out.flags(flags);
    out.precision(precision);
  }
} // namespace mbshell

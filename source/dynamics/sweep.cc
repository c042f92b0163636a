#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/core/parameters.h>
#include <mbshell/dynamics/dynamic_run.h>
#include <mbshell/dynamics/sweep.h>
#include <mbshell/shell/contact_barrier.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace mbshell
{
  namespace dynamics
  {
    using namespace dealii;

    const SelectionNames<SweepParameters::Mode> SweepParameters::mode_names =
      {{Mode::grid, "grid"}, {Mode::optimum, "optimum"}};
    const SelectionNames<bool> SweepParameters::islands_names =
      {{false, "best"}, {true, "every"}};

    void
    SweepParameters::add_parameters(ParameterHandler &prm)
    {
      DynamicParameters::add_parameters(prm);
      prm.enter_subsection("Sweep");
      add_selection(prm,
                    "Mode",
                    mode,
                    mode_names,
                    "grid: a run at every pair of the Frequencies and "
                    "Amplitudes; optimum: for each amplitude, the search "
                    "of the Search subsection for the frequency of the "
                    "largest settled speed (doc/sweeps.md, 'Finding the "
                    "optimum').");
      add_parameter(prm,
                    "Frequencies (MHz)",
                    frequencies_MHz,
                    "The forcing frequencies; each replaces Case/"
                    "Reference frequency (empty: that one alone).",
                    Patterns::List(Patterns::Double(1e-3, 100.)));
      add_parameter(prm,
                    "Amplitudes",
                    amplitudes,
                    "The forcing amplitudes eps; each replaces Forcing/"
                    "Amplitude (empty: that one alone).",
                    Patterns::List(Patterns::Double(0., 10.)));
      add_parameter(prm,
                    "Buckling threshold",
                    buckling_threshold,
                    "A run is 'buckled' if the largest |a_n| (n = 2..6) "
                    "over it exceeds this (doc/sweeps.md).",
                    Patterns::Double(0., 1.));
      add_parameter(prm,
                    "Case label",
                    case_label,
                    "The case column of sweep.csv.",
                    Patterns::Anything());
      prm.enter_subsection("Search");
      bracket_MHz = {search.lower, search.upper};
      add_parameter(prm,
                    "Bracket (MHz)",
                    bracket_MHz,
                    "Optimum mode: the frequencies between which the "
                    "largest settled speed is sought (lower, upper).",
                    Patterns::List(Patterns::Double(1e-3, 100.), 2, 2));
      add_parameter(prm,
                    "Tolerance (MHz)",
                    search.tolerance,
                    "Optimum mode: the search ends when the runs on both "
                    "sides of the fastest one are this close to it.",
                    Patterns::Double(1e-3, 10.));
      add_parameter(prm,
                    "Runs per round",
                    search.runs_per_round,
                    "Optimum mode: the runs placed at once (run in "
                    "parallel over the ranks): 1 is golden section, 2 "
                    "halves the bracket every round. The runs do not "
                    "depend on the number of ranks.",
                    Patterns::Integer(1, 64));
      add_parameter(prm,
                    "Maximum runs",
                    search.maximum_runs,
                    "Optimum mode: the runs of one search at most.",
                    Patterns::Integer(2, 1000));
      add_selection(prm,
                    "Islands",
                    search.every_island,
                    islands_names,
                    "Optimum mode: where failed runs cut the ok runs into "
                    "islands, best: the maximum of the fastest run's island "
                    "alone; every: of each island seen, the fastest first "
                    "(doc/sweeps.md, 'Islands').");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    SweepParameters::check()
    {
      DynamicParameters::check();
      auto unique = [](std::vector<double> v, const std::string &entry) {
        std::sort(v.begin(), v.end());
        const auto twice = std::adjacent_find(v.begin(), v.end());
        if (twice != v.end())
          throw BadParameter(entry,
                             format(*twice) + " twice",
                             "distinct values");
      };
      unique(frequencies_MHz, "Sweep/Frequencies (MHz)");
      if (mode == Mode::optimum)
        {
          if (!frequencies_MHz.empty())
            throw BadParameter("Sweep/Frequencies (MHz)",
                               format(frequencies_MHz.front()) + ", ...",
                               "no frequencies with Sweep/Mode = optimum "
                               "(the search chooses them)");
          search.lower = bracket_MHz[0];
          search.upper = bracket_MHz[1];
          if (!(search.lower < search.upper))
            throw BadParameter("Sweep/Search/Bracket (MHz)",
                               format(search.lower) + ", " +
                                 format(search.upper),
                               "a lower frequency below the upper one");
          if (2. * search.tolerance >= search.upper - search.lower)
            throw BadParameter("Sweep/Search/Tolerance (MHz)",
                               format(search.tolerance),
                               "less than half the bracket (" +
                                 format(search.upper - search.lower) + " MHz)");
        }
      unique(amplitudes, "Sweep/Amplitudes");
      // The label is the first column of sweep.csv, unquoted.
      if (case_label.find_first_of(",\"\n\r") != std::string::npos)
        throw BadParameter("Sweep/Case label",
                           case_label,
                           "a label without commas, quotes or line breaks "
                           "(it is a column of sweep.csv)");
    }

    std::vector<double>
    sweep_amplitudes(const SweepParameters &p)
    {
      return p.amplitudes.empty() ? std::vector<double>{p.forcing.amplitude} :
                                    p.amplitudes;
    }

    SweepRun
    sweep_run(const SweepParameters &p, const double f, const double e)
    {
      SweepRun r;
      r.f_MHz      = f;
      r.eps        = e;
      r.parameters = static_cast<const DynamicParameters &>(p);
      r.parameters.physical.frequency_MHz = f;
      r.parameters.forcing.amplitude      = e;
      // Exact values: folders of values that agree to 6 digits do not
      // collide.
      r.name = "f" + exact_text(f) + "MHz-eps" + exact_text(e);
      r.parameters.output.directory = p.output.directory + "/" + r.name;
      // Steps are in units of 1/omega: their number does not depend on the
      // frequency; a larger amplitude costs more iterations.
      r.cost =
        r.parameters.forcing.end_time() / r.parameters.steps.maximum * (1. + e);
      return r;
    }

    std::vector<SweepRun>
    plan_sweep(const SweepParameters &p)
    {
      const std::vector<double> fs =
        p.frequencies_MHz.empty() ?
          std::vector<double>{p.physical.frequency_MHz} :
          p.frequencies_MHz;
      std::vector<SweepRun> runs;
      for (const double f : fs)
        for (const double e : sweep_amplitudes(p))
          runs.push_back(sweep_run(p, f, e));
      std::stable_sort(runs.begin(),
                       runs.end(),
                       [](const auto &a, const auto &b) {
                         return a.cost > b.cost;
                       });
      return runs;
    }

    SweepSummary::SweepSummary(const DynamicRun &run,
                               const double      buckling_threshold)
      : run(run)
      , scales(run.scales())
      , threshold(buckling_threshold)
      , statistics(2. * numbers::PI)
    {
    }

    void
    SweepSummary::step(const postprocess::BubbleState &s)
    {
      const shell::ContactBarrier &contact = *run.scene().contact_geometry;
      const double                 gap     = contact.min_distance(run.shape());
      // The area stretch of this state inside the elements (off the poles,
      // where lambda_phi is a 0/0 limit).
      const shell::ShellModel &model  = run.scene().model;
      const unsigned int       points = 4 * model.curve().n_elements();
      double                   lowest = std::numeric_limits<double>::infinity(),
             highest                  = -lowest;
      for (unsigned int i = 0; i < points; ++i)
        {
          const auto   k = model.kinematics(run.shape(), (i + 0.5) / points);
          const double stretch = k.lambda_s * k.lambda_p;
          lowest               = std::min(lowest, stretch);
          highest              = std::max(highest, stretch);
        }
      if (!started)
        {
          started = true;
          z0      = s.z_cm;
          V_min = V_max = s.V_over_V0;
          t_first = t_last = s.t;
          min_gap          = gap;
          area_min         = lowest;
          area_max         = highest;
        }
      area_min = std::min(area_min, lowest);
      area_max = std::max(area_max, highest);
      if (gap < contact.gap())
        time_in_contact += s.t - t_last;
      t_last  = s.t;
      min_gap = std::min(min_gap, gap);
      z_last  = s.z_cm;
      V_min   = std::min(V_min, s.V_over_V0);
      V_max   = std::max(V_max, s.V_over_V0);
      for (unsigned int n = 0; n < 5; ++n)
        max_abs_a[n] = std::max(max_abs_a[n], std::abs(s.a[n + 2]));
      for (const auto &p : statistics.add(s))
        periods.push_back(p);
    }

    SweepRow
    SweepSummary::row() const
    {
      SweepRow r;
      auto     speed = [this](const postprocess::PeriodSummary &p) {
        return postprocess::mean_speed(p, scales);
      };
      r.periods_run = periods.size();
      if (!periods.empty())
        {
          const unsigned int first = periods.size() / 2;
          const unsigned int n     = periods.size() - first;
          double             sum = 0., sum2 = 0.;
          for (unsigned int i = first; i < periods.size(); ++i)
            {
              const double u = speed(periods[i]);
              sum += u;
              sum2 += u * u;
            }
          r.u_mean = sum / n;
          r.u_std =
            n > 1 ?
              std::sqrt(
                std::max(0., (sum2 - n * r.u_mean * r.u_mean) / (n - 1))) :
              0.;
          r.u_last = speed(periods.back());
        }
      r.z_total_um = (z_last - z0) * scales.length * 1e6;
      r.V_min      = V_min;
      r.V_max      = V_max;
      r.max_abs_a  = max_abs_a;
      r.dominant_mode =
        2 + std::distance(max_abs_a.begin(),
                          std::max_element(max_abs_a.begin(), max_abs_a.end()));
      r.buckled          = max_abs_a[r.dominant_mode - 2] > threshold;
      const double t_run = t_last - t_first;
      r.contact_fraction = t_run > 0. ? time_in_contact / t_run : 0.;
      r.min_gap_um       = min_gap * scales.length * 1e6;
      r.area_stretch_min = area_min;
      r.area_stretch_max = area_max;
      std::vector<double> u;
      for (const auto &p : periods)
        u.push_back(speed(p));
      const Forcing &forcing = run.parameters().forcing;
      const auto     v       = settling_verdict(u, forcing.settling);
      r.settled              = v.settled;
      r.u_settled            = v.u;
      r.u_uncertainty        = v.uncertainty;
      r.stop                 = !forcing.until_settled ? "duration" :
                               v.settled              ? "settled" :
                                                        "max periods";
      return r;
    }

    void
    SweepSummary::save(checkpoint::Out &archive) const
    {
      archive << statistics << periods << started << z0 << z_last << V_min
              << V_max << max_abs_a << t_first << t_last << time_in_contact
              << min_gap << area_min << area_max;
    }

    void
    SweepSummary::load(checkpoint::In &archive)
    {
      archive >> statistics >> periods >> started >> z0 >> z_last >> V_min >>
        V_max >> max_abs_a >> t_first >> t_last >> time_in_contact >> min_gap >>
        area_min >> area_max;
    }

    namespace
    {
      /// A CSV field in double quotes (RFC 4180): the diagnosis holds
      /// commas; a line break becomes a space, so that a row is a line.
      std::string
      quoted_field(const std::string &text)
      {
        std::string q = "\"";
        for (const char c : text)
          q += c == '"' ? std::string("\"\"") :
                          std::string(1, c == '\n' ? ' ' : c);
        return q + '"';
      }

      /// The fields of a CSV line, quoted ones unquoted.
      std::vector<std::string>
      csv_fields(const std::string &line)
      {
        std::vector<std::string> fields(1);
        bool                     quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i)
          {
            const char c = line[i];
            if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
              fields.back() += line[++i];
            else if (c == '"')
              quoted = !quoted;
            else if (c == ',' && !quoted)
              fields.emplace_back();
            else
              fields.back() += c;
          }
        return fields;
      }
    } // namespace

    void
    write_sweep_table(const std::string           &filename,
                      const std::string           &case_label,
                      const std::vector<SweepRow> &rows)
    {
      std::ofstream out(output_manifest::recorded(filename));
      out << std::setprecision(10)
          << "case,f_MHz,eps,periods_run,u_mean_m_per_s,u_std_m_per_s,"
             "u_last_m_per_s,z_total_um,V_min,V_max,max_abs_a2,max_abs_a3,"
             "max_abs_a4,max_abs_a5,max_abs_a6,dominant_mode,buckled,status,"
             "stopped_at_periods,wall_s,contact_fraction,min_gap_um,"
             "settled,stop,u_settled_m_per_s,u_uncertainty_m_per_s,"
             "min_area_stretch,max_area_stretch,diagnosis\n";
      for (const SweepRow &r : rows)
        {
          // f and eps exactly: a resumed sweep compares them with its own.
          out << case_label << ',' << exact_text(r.f_MHz) << ','
              << exact_text(r.eps) << ',' << r.periods_run << ',' << r.u_mean
              << ',' << r.u_std << ',' << r.u_last << ',' << r.z_total_um << ','
              << r.V_min << ',' << r.V_max;
          for (const double a : r.max_abs_a)
            out << ',' << a;
          out << ',' << r.dominant_mode << ',' << r.buckled << ',' << r.status
              << ',' << r.stopped_at_periods << ',' << r.wall_s << ','
              << r.contact_fraction << ',' << r.min_gap_um << ',' << r.settled
              << ',' << r.stop << ',' << r.u_settled << ',' << r.u_uncertainty
              << ',' << r.area_stretch_min << ',' << r.area_stretch_max << ','
              << quoted_field(r.diagnosis) << '\n';
        }
      check_written(out, filename);
    }

    std::vector<SweepRow>
    read_sweep_table(const std::string &filename)
    {
      std::ifstream in(filename);
      std::string   line;
      if (!in || !std::getline(in, line) || line.rfind("case,f_MHz,", 0) != 0)
        throw std::runtime_error(filename + " is not a sweep table");
      std::vector<SweepRow> rows;
      for (unsigned int number = 2; std::getline(in, line); ++number)
        {
          const std::vector<std::string> f = csv_fields(line);
          if (f.size() != 29 && f.size() != 27 && f.size() != 23 &&
              f.size() != 21 && f.size() != 19)
            throw std::runtime_error(
              filename + ", line " + std::to_string(number) + ": " +
              std::to_string(f.size()) + " columns instead of 29");
          SweepRow r;
          try
            {
              r.f_MHz       = std::stod(f[1]);
              r.eps         = std::stod(f[2]);
              r.periods_run = std::stoul(f[3]);
              r.u_mean      = std::stod(f[4]);
              r.u_std       = std::stod(f[5]);
              r.u_last      = std::stod(f[6]);
              r.z_total_um  = std::stod(f[7]);
              r.V_min       = std::stod(f[8]);
              r.V_max       = std::stod(f[9]);
              for (unsigned int n = 0; n < 5; ++n)
                r.max_abs_a[n] = std::stod(f[10 + n]);
              r.dominant_mode = std::stoul(f[15]);
              r.buckled       = std::stoi(f[16]) != 0;
              r.status        = f[17];
              if (f.size() >= 21)
                {
                  r.stopped_at_periods = std::stod(f[18]);
                  r.wall_s             = std::stod(f[19]);
                  r.diagnosis          = f.back();
                }
              if (f.size() >= 23)
                {
                  r.contact_fraction = std::stod(f[20]);
                  r.min_gap_um       = std::stod(f[21]);
                }
              r.area_stretch_min = r.area_stretch_max =
                std::numeric_limits<double>::quiet_NaN();
              if (f.size() == 29)
                {
                  r.area_stretch_min = std::stod(f[26]);
                  r.area_stretch_max = std::stod(f[27]);
                }
              if (f.size() >= 27)
                {
                  r.settled       = std::stoi(f[22]) != 0;
                  r.stop          = f[23];
                  r.u_settled     = std::stod(f[24]);
                  r.u_uncertainty = std::stod(f[25]);
                }
              if (f.size() == 19)
                r.wall_s = std::stod(f[18]);
            }
          catch (const std::logic_error &)
            {
              throw std::runtime_error(filename + ", line " +
                                       std::to_string(number) +
                                       ": a value is not a number");
            }
          rows.push_back(r);
        }
      return rows;
    }
  } // namespace dynamics
} // namespace mbshell

// The optimum mode of mbshell-sweep (dynamics/frequency_search.h,
// doc/sweeps.md).

#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/core/parameters.h>
#include <mbshell/dynamics/frequency_search.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace mbshell
{
  namespace dynamics
  {
    double
    search_objective(const SweepRow &row)
    {
      if (row.status != "ok")
        return -std::numeric_limits<double>::infinity();
      return std::abs(std::isfinite(row.u_settled) ? row.u_settled :
                                                     row.u_mean);
    }

    namespace
    {
      /// An uncertainty that is not there (fewer than 2k periods) is 0.
      double
      uncertainty(const SweepRow &row)
      {
        return std::isfinite(row.u_uncertainty) ? row.u_uncertainty : 0.;
      }
    } // namespace

    FrequencySearch::FrequencySearch(const SweepParameters &p)
      : parameters(p)
    {
      for (const double e : sweep_amplitudes(p))
        searches.push_back({e, OptimumSearch(p.search), {}, 0});
    }

    std::vector<SweepRun>
    FrequencySearch::next_round() const
    {
      std::vector<SweepRun> runs;
      for (const Search &s : searches)
        for (const double f : s.search.next_round())
          runs.push_back(sweep_run(parameters, f, s.eps));
      // The most expensive first (a larger amplitude), as a grid sweep.
      std::stable_sort(runs.begin(),
                       runs.end(),
                       [](const auto &a, const auto &b) {
                         return a.cost > b.cost;
                       });
      return runs;
    }

    void
    FrequencySearch::add_round(const std::vector<SweepRow> &rows)
    {
      ++round;
      for (Search &s : searches)
        {
          const std::size_t before = s.records.size();
          for (const SweepRow &row : rows)
            if (row.eps == s.eps)
              {
                s.search.add(row.f_MHz, search_objective(row));
                s.records.push_back({round, row, {}, ""});
              }
          if (s.records.size() == before)
            continue;
          ++s.rounds;
          for (std::size_t i = before; i < s.records.size(); ++i)
            {
              s.records[i].bracket = s.search.bracket();
              s.records[i].state   = s.search.state();
            }
        }
    }

    std::vector<SweepRow>
    FrequencySearch::rows() const
    {
      std::vector<SweepRow> all;
      for (const Search &s : searches)
        for (const Record &r : s.records)
          all.push_back(r.row);
      return all;
    }

    bool
    FrequencySearch::all_converged() const
    {
      return std::all_of(searches.begin(), searches.end(), [](const auto &s) {
        return s.search.state() == "converged";
      });
    }

    std::string
    FrequencySearch::summary() const
    {
      std::ostringstream out;
      out << std::setprecision(6);
      for (const Search &s : searches)
        {
          const auto b = s.search.bracket();
          out << "eps " << s.eps << ": " << s.search.state() << " after "
              << s.search.runs() << " runs in " << s.rounds << " rounds";
          if (std::isfinite(b.value))
            out << "; fastest at " << b.best << " MHz in [" << b.lower << ", "
                << b.upper << "], u = " << b.value << " m/s";
          out << '\n';
        }
      return out.str();
    }

    void
    FrequencySearch::write(const std::string &directory) const
    {
      const std::string label = parameters.case_label;
      {
        const std::string filename = directory + "/search.csv";
        std::ofstream     out(output_manifest::recorded(filename));
        out << std::setprecision(10)
            << "case,eps,round,f_MHz,status,stop,settled,periods_run,"
               "u_objective_m_per_s,u_uncertainty_m_per_s,lower_MHz,"
               "best_MHz,upper_MHz,state\n";
        for (const Search &s : searches)
          for (const Record &r : s.records)
            out << label << ',' << exact_text(s.eps) << ',' << r.round << ','
                << exact_text(r.row.f_MHz) << ',' << r.row.status << ','
                << r.row.stop << ',' << r.row.settled << ','
                << r.row.periods_run << ',' << search_objective(r.row) << ','
                << r.row.u_uncertainty << ',' << exact_text(r.bracket.lower)
                << ',' << exact_text(r.bracket.best) << ','
                << exact_text(r.bracket.upper) << ',' << r.state << '\n';
        check_written(out, filename);
      }
      const std::string filename = directory + "/optimum.csv";
      std::ofstream     out(output_manifest::recorded(filename));
      out << std::setprecision(10)
          << "case,eps,state,runs,rounds,f_best_MHz,u_best_m_per_s,"
             "u_uncertainty_m_per_s,settled,lower_MHz,upper_MHz,"
             "f_parabola_MHz,f_indistinct_lower_MHz,"
             "f_indistinct_upper_MHz,islands\n";
      for (const Search &s : searches)
        {
          const auto b = s.search.bracket();
          out << label << ',' << exact_text(s.eps) << ',' << s.search.state()
              << ',' << s.search.runs() << ',' << s.rounds << ',';
          const auto best =
            std::find_if(s.records.begin(), s.records.end(), [&](auto &r) {
              return r.row.f_MHz == b.best && std::isfinite(b.value);
            });
          if (best == s.records.end())
            {
              out << "nan,nan,nan,0,nan,nan,nan,nan,nan,0\n";
              continue;
            }
          // The runs whose speed is within the two uncertainties of the
          // best one: the search cannot tell them apart.
          double lo = b.best, hi = b.best;
          for (const Record &r : s.records)
            if (search_objective(r.row) + uncertainty(r.row) >=
                b.value - uncertainty(best->row))
              {
                lo = std::min(lo, r.row.f_MHz);
                hi = std::max(hi, r.row.f_MHz);
              }
          out << exact_text(b.best) << ',' << b.value << ','
              << best->row.u_uncertainty << ',' << best->row.settled << ','
              << exact_text(b.lower) << ',' << exact_text(b.upper) << ','
              << s.search.parabolic_estimate() << ',' << exact_text(lo) << ','
              << exact_text(hi) << ',' << s.search.islands().size() << '\n';
        }
      check_written(out, filename);
    }

    std::vector<SweepRun>
    FrequencySearch::existing_runs(const SweepParameters &p)
    {
      std::vector<SweepRun> runs;
      if (!std::filesystem::is_directory(p.output.directory))
        return runs;
      const auto amplitudes = sweep_amplitudes(p);
      for (const auto &entry :
           std::filesystem::directory_iterator(p.output.directory))
        {
          const std::string name = entry.path().filename().string();
          const auto        mark = name.find("MHz-eps");
          if (!entry.is_directory() || name.rfind("f", 0) != 0 ||
              mark == std::string::npos)
            continue;
          try
            {
              const double   f = std::stod(name.substr(1, mark - 1));
              const double   e = std::stod(name.substr(mark + 7));
              const SweepRun r = sweep_run(p, f, e);
              if (r.name == name && f > p.search.lower && f < p.search.upper &&
                  std::count(amplitudes.begin(), amplitudes.end(), e))
                runs.push_back(r);
            }
          catch (const std::logic_error &)
            {
              // not the folder of a run
            }
        }
      return runs;
    }
  } // namespace dynamics
} // namespace mbshell

#ifndef mbshell_postprocess_time_series_h
#define mbshell_postprocess_time_series_h

#include <deal.II/lac/vector.h>

#include <mbshell/core/checkpoint.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/shell/shell_model.h>

#include <boost/serialization/array.hpp>

#include <array>
#include <string>

namespace mbshell
{
  namespace postprocess
  {
    /// One row of a dynamic run's time series (dimensionless values).
    struct BubbleState
    {
      double                t         = 0.;
      double                V_over_V0 = 1.;
      double                P_G       = 0.;
      double                R_eq      = 1.;
      double                z_cm = 0.; // centroid displacement z_cm - z_cm(0)
      std::array<double, 7> a{};       // Legendre modes a0..a6, a1 = z_cm
      double                F_P        = 0.;
      double                F_V        = 0.;
      double                dt         = 0.;
      unsigned int          newton_its = 0;
      unsigned int          linear_its = 0;
      double min_det         = 1.; // mesh quality min det(dx/dX) (1: no mesh)
      double volume_mismatch = 0.; // |V_mesh - V_shell| / V_shell

      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &t &V_over_V0 &P_G &R_eq &z_cm &a &F_P &F_V &dt &newton_its
          &linear_its &min_det &volume_mismatch;
      }
    };

    /**
     * The shape part of a row from the shell curve q: volume ratio,
     * equivalent radius, centroid displacement from z_cm0 and the Legendre
     * modes about the centroid (model.md §8).
     */
    BubbleState
    shape_state(const shell::ShellModel      &model,
                const dealii::Vector<double> &q,
                const double                  z_cm0);

    /**
     * An output table in SI units: the CSV file and the scales its rows
     * are converted with (the base of timeseries.csv and periods.csv).
     */
    class ScaledTableWriter
    {
    public:
      /// append: continue the file of a resumed run (no header).
      ScaledTableWriter(const std::string &filename,
                        const std::string &header,
                        const Scales      &scales,
                        const bool         append)
        : out(filename, header, append)
        , scales(scales)
      {
      }
      /// The table's rows so far, and the cut back to them on resuming.
      CsvTable &
      table()
      {
        return out;
      }

    protected:
      CsvTable     out;
      const Scales scales;
    };

    /**
     * timeseries.csv: the column contract of mbshell-dynamics, header row
     * first, SI columns named with their units.
     */
    class TimeSeriesWriter : public ScaledTableWriter
    {
    public:
      /// append: continue the file of a resumed run (no header).
      TimeSeriesWriter(const std::string &filename,
                       const Scales      &scales,
                       const bool         append = false);

      void
      write(const BubbleState &s);
    };
  } // namespace postprocess
} // namespace mbshell

#endif

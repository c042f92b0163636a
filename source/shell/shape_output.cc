#include <deal.II/base/data_out_base.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/shell/shape_output.h>

#include <fstream>
#include <iomanip>

namespace mbshell
{
  namespace shell
  {
    using namespace dealii;

    void
    write_shape(const ShellModel     &model,
                const Vector<double> &q,
                const double          length_um,
                const std::string    &basename)
    {
      const shell::BSplineCurve         &curve = model.curve();
      const double                       zc    = model.centroid_z(q);
      const unsigned int                 n     = 8 * curve.n_elements();
      std::vector<Point<2>>              points(n + 1);
      std::vector<std::array<double, 4>> data(n + 1);
      std::ofstream csv(output_manifest::recorded(basename + ".csv"));
      csv << "xi,x_um,z_um,lambda_s,lambda_phi,K_s,K_phi\n"
          << std::setprecision(10);
      for (unsigned int i = 0; i <= n; ++i)
        {
          // stay off the poles, where lambda_phi is a 0/0 limit
          const double xi = std::min(std::max(double(i) / n, 1e-9), 1. - 1e-9);
          const auto   p  = curve.evaluate(q, xi);
          const auto   k  = model.kinematics(q, xi);
          points[i]       = Point<2>(p.x * length_um, (p.z - zc) * length_um);
          data[i]         = {{k.lambda_s, k.lambda_p, k.K_s, k.K_p}};
          csv << xi << ',' << points[i][0] << ',' << points[i][1] << ','
              << k.lambda_s << ',' << k.lambda_p << ',' << k.K_s << ',' << k.K_p
              << '\n';
        }
      std::vector<DataOutBase::Patch<1, 2>> patches(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          patches[i].vertices[0]    = points[i];
          patches[i].vertices[1]    = points[i + 1];
          patches[i].patch_index    = i;
          patches[i].n_subdivisions = 1;
          patches[i].reference_cell = ReferenceCells::Line;
          patches[i].data.reinit(4, 2);
          for (unsigned int c = 0; c < 4; ++c)
            {
              patches[i].data(c, 0) = data[i][c];
              patches[i].data(c, 1) = data[i + 1][c];
            }
        }
      const std::vector<std::string> names = {"lambda_s",
                                              "lambda_phi",
                                              "K_s",
                                              "K_phi"};
      std::ofstream vtu(output_manifest::recorded(basename + ".vtu"));
      DataOutBase::write_vtu(
        patches,
        names,
        std::vector<std::tuple<
          unsigned int,
          unsigned int,
          std::string,
          DataComponentInterpretation::DataComponentInterpretation>>(),
        DataOutBase::VtkFlags(),
        vtu);
      check_written(csv, basename + ".csv");
      check_written(vtu, basename + ".vtu");
    }

    void
    write_pvd(const std::string                                 &filename,
              const std::vector<std::pair<double, std::string>> &records)
    {
      std::ofstream out(output_manifest::recorded(filename));
      try
        {
          DataOutBase::write_pvd_record(out, records);
        }
      catch (const ExceptionBase &)
        {
          out.setstate(std::ios::badbit); // deal.II's ExcIO: named below
        }
      check_written(out, filename);
    }
  } // namespace shell
} // namespace mbshell

// The static study (statics/static_study.h): the parameters of
// mbshell-static's file and the sequence of branches it follows and writes.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/shell/contact_barrier.h>
#include <mbshell/shell/shape_modes.h>
#include <mbshell/shell/shape_output.h>
#include <mbshell/statics/spherical_branch.h>
#include <mbshell/statics/static_scene.h>
#include <mbshell/statics/static_study.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>

namespace mbshell
{
  namespace statics
  {
    using namespace dealii;
    using Location = StaticStudyParameters::Location;

    void
    StaticStudyParameters::add_parameters(ParameterHandler &prm)
    {
      physical.add_parameters(prm);
      shell_laws.add_parameters(prm);
      shape.add_parameters(prm);
      settings.add_parameters(prm);
      fit.add_parameters(prm);
      shell.add_parameters(prm);
      contact.add_parameters(prm);
      output.add_parameters(prm);
      prm.enter_subsection("Study");
      add_parameter(prm,
                    "Spherical branch",
                    spherical,
                    "Follow the perfect sphere's spherical branch.");
      add_parameter(prm,
                    "Number of post-buckling branches",
                    n_post,
                    "Branches switched onto at the first bifurcation "
                    "points of the spherical branch (named P<mode>).",
                    Patterns::Integer(0, 10));
      prm.declare_entry("Imperfect branches",
                        "north, both",
                        Patterns::List(Patterns::Selection("north|both"), 0, 2),
                        "Dimple at the north pole and/or at both poles.");
      prm.add_action("Imperfect branches", [this](const std::string &list) {
        imperfect.clear();
        for (const std::string &where : Utilities::split_string_list(list))
          {
            const Location l =
              parse_selection(where,
                              shell::ReferenceShapeParameters::location_names,
                              "Study/Imperfect branches");
            if (std::find(imperfect.begin(), imperfect.end(), l) !=
                imperfect.end())
              throw BadParameter("Study/Imperfect branches",
                                 list,
                                 "each of north, both at most once");
            imperfect.push_back(l);
          }
      });
      add_parameter(prm,
                    "Maximum eps",
                    limits.eps_max,
                    "A branch stops beyond this overpressure.",
                    Patterns::Double(0.));
      add_parameter(prm,
                    "Minimum eps",
                    limits.eps_min,
                    "A branch stops below this overpressure.",
                    Patterns::Double(-1.));
      add_parameter(prm,
                    "Minimum V/V0",
                    limits.V_ratio_min,
                    "A branch stops below this volume ratio.",
                    Patterns::Double(0.05, 1.));
      add_parameter(prm,
                    "Shape eps values",
                    shape_eps,
                    "Shapes are written wherever a branch crosses these eps.",
                    Patterns::List(Patterns::Double(-1.), 0, 100));
      prm.leave_subsection();
    }

    void
    StaticStudyParameters::check() const
    {
      shell_laws.check();
      contact.check(Scales(physical));
      settings.check();
      fit.check();
      output.check();
      if (n_post > 0 && !spherical)
        throw BadParameter("Study/Number of post-buckling branches",
                           std::to_string(n_post),
                           "0 unless 'Spherical branch' is true (post-"
                           "buckling branches start on the spherical branch)");
      if (!(limits.eps_min < limits.eps_max))
        throw BadParameter("Study/Minimum eps",
                           format(limits.eps_min),
                           "a value below Maximum eps");
      // Every dimpled shape now, so that a bad one is refused before
      // anything is written (and by --validate).
      const shell::BSplineCurve curve(shell.n_elements);
      for (const Location where : imperfect)
        {
          shell::ReferenceShapeParameters dimple = shape;
          dimple.location                        = where;
          shell::make_reference_shape(curve, dimple);
        }
    }

    namespace
    {
      /// The point at eps = target between two consecutive points a, b.
      using PointAtEps = std::function<
        BranchPoint(const BranchPoint &a, const BranchPoint &b, double target)>;

      /// Shape points on a continued branch: located in arclength.
      PointAtEps
      along(const Continuation &cont)
      {
        return [&cont](const BranchPoint &a,
                       const BranchPoint &b,
                       const double       target) {
          return cont.point_at_eps(a, target, cont.step_between(a, b));
        };
      }

      void
      write_branch(const StaticScene           &scene,
                   const Continuation          &cont,
                   const Branch                &branch,
                   const PointAtEps            &point_at_eps,
                   const std::string           &name,
                   const Scales                &scales,
                   const StaticStudyParameters &p)
      {
        const auto   &model = scene.model;
        std::ofstream csv(output_manifest::recorded(
          p.output.directory + "/branch-" + name + ".csv"));
        csv
          << "arclength,eps,V_over_V0,stable,n_negative,min_eigenvalue,P_G_Pa,"
             "P_inf_Pa,z_north_um,z_south_um,R_eq_um,A_over_A0,a2,a3,a4,a5,a6,"
             "newton_its,min_gap_um\n"
          << std::setprecision(10);
        const double um = scales.length * 1e6;
        for (const auto &pt : branch.points)
          {
            const double V  = model.volume(pt.q);
            const double zc = model.centroid_z(pt.q);
            const auto   a  = shell::shape_modes(model, pt.q, 6);
            csv << pt.arclength << ',' << pt.eps << ',' << cont.V_ratio(pt)
                << ',' << (pt.n_negative == 0 ? 1 : 0) << ',' << pt.n_negative
                << ',' << (pt.eigenvalues.empty() ? 0. : pt.eigenvalues[0])
                << ',' << scene.problem.gas_pressure(V) * scales.pressure << ','
                << scene.problem.far_field_pressure(pt.eps) * scales.pressure
                << ',' << (model.curve().evaluate(pt.q, 0.).z - zc) * um << ','
                << (model.curve().evaluate(pt.q, 1.).z - zc) * um << ','
                << std::cbrt(3. * V / (4. * M_PI)) * um << ','
                << model.area(pt.q) / model.reference_area();
            for (unsigned int n = 2; n <= 6; ++n)
              csv << ',' << a[n];
            csv << ',' << pt.newton_iterations << ','
                << (scene.contact_geometry ?
                      scene.contact_geometry->min_distance(pt.q) * um :
                      std::numeric_limits<double>::quiet_NaN())
                << '\n';
          }
        check_written(csv, p.output.directory + "/branch-" + name + ".csv");

        // Shapes wherever the branch crosses a listed eps.
        std::vector<std::pair<double, std::string>> records;
        for (unsigned int i = 0; i + 1 < branch.points.size(); ++i)
          for (const double target : p.shape_eps)
            {
              const auto &a = branch.points[i], &b = branch.points[i + 1];
              if (!brackets(a, b, target))
                continue;
              const BranchPoint x = point_at_eps(a, b, target);
              const std::string base =
                "shape-" + name + "-" + std::to_string(records.size());
              shell::write_shape(model,
                                 x.q,
                                 um,
                                 p.output.directory + "/" + base);
              records.emplace_back(x.arclength, base + ".vtu");
            }
        shell::write_pvd(p.output.directory + "/shapes-" + name + ".pvd",
                         records);
      }

      void
      write_defect_fit(const DefectFitResult       &fit,
                       const StaticStudyParameters &p)
      {
        const std::string dir = p.output.directory;
        std::ofstream csv(output_manifest::recorded(dir + "/defect-fit.csv"));
        csv << "theta0,w0,R0_over_Rsph,sigma_theta0,sigma_w0,correlation,"
               "rms_residual,chi2_per_dof,uncertainty,points,iterations,"
               "branches,converged,why\n"
            << std::setprecision(10) << fit.theta0 << ',' << fit.w0 << ','
            << fit.ratio << ',' << fit.sigma_theta0 << ',' << fit.sigma_w0
            << ',' << fit.correlation << ',' << fit.rms_residual << ','
            << fit.chi2_per_dof << ',' << p.fit.uncertainty << ','
            << p.fit.points.size() << ',' << fit.iterations << ','
            << fit.branches << ',' << fit.converged << ",\"" << fit.why
            << "\"\n";
        check_written(csv, dir + "/defect-fit.csv");
        std::ofstream points(
          output_manifest::recorded(dir + "/defect-fit-points.csv"));
        points << "eps,V_over_V0,V_over_V0_fit,residual\n"
               << std::setprecision(10);
        for (unsigned int k = 0; k < p.fit.points.size(); ++k)
          points << p.fit.points[k].eps << ',' << p.fit.points[k].V_ratio << ','
                 << fit.V_model[k] << ','
                 << fit.V_model[k] - p.fit.points[k].V_ratio << '\n';
        check_written(points, dir + "/defect-fit-points.csv");
      }
    } // namespace

    StaticStudy::StaticStudy(const StaticStudyParameters &parameters)
      : p(parameters)
    {
    }

    std::vector<std::string>
    StaticStudy::outputs()
    {
      return {"branch-*.csv",
              "shape-*.csv",
              "shape-*.vtu",
              "shapes-*.pvd",
              "critical-points.csv",
              "branches.csv",
              "defect-fit.csv",
              "defect-fit-points.csv"};
    }

    bool
    StaticStudy::run() const
    {
      const Scales              scales(p.physical);
      const shell::BSplineCurve curve(p.shell.n_elements);
      Timer                     timer;
      std::ofstream             critical(
        output_manifest::recorded(p.output.directory + "/critical-points.csv"));
      critical << "branch,type,eps,V_over_V0,mode\n" << std::setprecision(10);
      // Why each branch ended (quoted: the reasons hold commas).
      std::ofstream branches(
        output_manifest::recorded(p.output.directory + "/branches.csv"));
      branches << "branch,points,critical_points,solver_failure,termination\n";
      bool failed = false;
      // A line at most every 10 s while a branch is followed, so that a
      // fine shell (1024 elements: a dense eigenproblem per point) shows
      // that it is alive; not in test mode (deterministic output).
      auto progress = [&](const std::string &name, const Continuation &cont) {
        return
          [&, name, last = timer.wall_time()](const BranchPoint &pt) mutable {
            if (p.output.test_mode || timer.wall_time() < last + 10.)
              return;
            last = timer.wall_time();
            std::cout << "  " << name << ": eps = " << format(pt.eps)
                      << ", V/V0 = " << format(cont.V_ratio(pt)) << " ["
                      << std::fixed << std::setprecision(1) << last << " s]"
                      << std::defaultfloat << std::endl;
          };
      };

      auto report = [&](const std::string  &name,
                        const StaticScene  &scene,
                        const Continuation &cont,
                        const Branch       &b,
                        const PointAtEps   &point_at_eps) {
        write_branch(scene, cont, b, point_at_eps, name, scales, p);
        for (const auto &c : b.critical)
          critical << name << ',' << c.type << ',' << c.point.eps << ','
                   << cont.V_ratio(c.point) << ',' << c.mode << std::endl;
        std::cout << "branch " << std::setw(12) << std::left << name
                  << std::right << " points " << std::setw(5) << b.points.size()
                  << ", critical points " << b.critical.size()
                  << ", ended: " << b.termination;
        if (!p.output.test_mode)
          std::cout << " [" << std::fixed << std::setprecision(1)
                    << timer.wall_time() << " s]" << std::defaultfloat;
        std::cout << std::endl;
        failed = failed || b.failed;
        branches << name << ',' << b.points.size() << ',' << b.critical.size()
                 << ',' << b.failed << ",\"" << b.termination << "\""
                 << std::endl;
        check_written(critical, p.output.directory + "/critical-points.csv");
        check_written(branches, p.output.directory + "/branches.csv");
      };

      // The defect of the dimpled branches: the Imperfection's, or the one
      // fitted to Defect fit/Points.
      shell::ReferenceShapeParameters defect = p.shape;
      if (!p.fit.points.empty())
        {
          const NorthBranchModel          model(curve,
                                       scales,
                                       p.shell_laws.laws(),
                                       p.shape,
                                       p.shell.n_quadrature,
                                       p.contact,
                                       p.settings,
                                       p.limits);
          shell::ReferenceShapeParameters start = p.shape;
          start.location = shell::ReferenceShapeParameters::Location::north;
          const DefectFitResult fit =
            fit_defect(model,
                       p.fit.points,
                       shell::make_reference_shape(curve, start).theta0,
                       p.shape.w0,
                       p.fit.uncertainty,
                       p.fit.max_iterations);
          write_defect_fit(fit, p);
          std::cout << std::setprecision(6)
                    << "defect fit: theta0 = " << fit.theta0 << " +- "
                    << fit.sigma_theta0 << ", w0 = " << fit.w0 << " +- "
                    << fit.sigma_w0 << " (correlation " << fit.correlation
                    << "), R0/R_sph = " << fit.ratio << ", rms residual "
                    << fit.rms_residual << ", chi2 per dof " << fit.chi2_per_dof
                    << "; " << fit.iterations << " iterations, " << fit.branches
                    << " branches: " << fit.why << std::endl;
          if (!fit.converged)
            {
              std::cout << "defect fit did not converge: no dimpled branch "
                           "followed"
                        << std::endl;
              return false;
            }
          defect = model.shape(fit.theta0, fit.w0);
        }

      // The scene of the study's shell with the defect's dimple (or none)
      // at where.
      const auto scene_with = [&](const Location where) {
        shell::ReferenceShapeParameters shape = defect;
        shape.location                        = where;
        return std::make_unique<const StaticScene>(curve,
                                                   scales,
                                                   p.shell_laws.laws(),
                                                   shape,
                                                   p.shell.n_quadrature,
                                                   p.contact);
      };
      if (p.spherical)
        {
          const auto         sphere_scene = scene_with(Location::none);
          const StaticScene &scene        = *sphere_scene;
          const Continuation cont(scene.problem, p.settings);
          const PointAtEps   on_branch = along(cont);
          // The perfect sphere's own branch by the reduced radial model,
          // with the stability of the full discrete shell.
          const SphericalBranch sphere(cont,
                                       scene.problem,
                                       scene.shape.q,
                                       p.settings);
          const Branch b = sphere.follow(p.limits, progress("spherical", cont));
          report("spherical",
                 scene,
                 cont,
                 b,
                 [&](const BranchPoint &a,
                     const BranchPoint &,
                     const double target) {
                   return sphere.point(target,
                                       a.q * scene.shape.q /
                                         (scene.shape.q * scene.shape.q));
                 });
          unsigned int n_done = 0;
          for (const auto &c : b.critical)
            if (c.type == "bifurcation" && n_done < p.n_post)
              {
                ++n_done;
                const std::string name = "P" + std::to_string(c.mode);
                const Branch      post = cont.follow(cont.switch_branch(c),
                                                p.limits,
                                                progress(name, cont));
                report(name, scene, cont, post, on_branch);
              }
        }
      for (const Location where : p.imperfect)
        {
          const auto         dimple_scene = scene_with(where);
          const StaticScene &scene        = *dimple_scene;
          const Continuation cont(scene.problem, p.settings);
          const PointAtEps   on_branch = along(cont);
          const std::string  name =
            "dimple-" +
            selection_name(where,
                           shell::ReferenceShapeParameters::location_names);
          std::cout << std::setprecision(6) << name
                    << ": theta0 = " << scene.shape.theta0
                    << ", R0/R_sph = " << scene.shape.ratio << std::endl;
          report(name,
                 scene,
                 cont,
                 cont.follow(cont.start(scene.shape.q, 0.),
                             p.limits,
                             progress(name, cont)),
                 on_branch);
        }
      return !failed;
    }
  } // namespace statics
} // namespace mbshell

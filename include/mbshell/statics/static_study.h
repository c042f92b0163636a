#ifndef mbshell_statics_static_study_h
#define mbshell_statics_static_study_h

#include <mbshell/core/parameters.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/core/program.h>
#include <mbshell/shell/contact_parameters.h>
#include <mbshell/shell/discretisation.h>
#include <mbshell/shell/law_parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/statics/continuation.h>
#include <mbshell/statics/defect_fit.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace statics
  {
    /// Every entry of a static study's parameter file (mbshell-static).
    struct StaticStudyParameters
    {
      using Location = shell::ReferenceShapeParameters::Location;

      PhysicalParameters              physical;
      shell::ShellLawParameters       shell_laws;
      shell::ReferenceShapeParameters shape;
      ContinuationSettings            settings;
      DefectFitParameters             fit;
      shell::ShellDiscretisation      shell;
      shell::ContactParameters        contact;
      /// Follow the perfect sphere's spherical branch, and switch onto
      /// n_post of its post-buckling branches.
      bool                  spherical = true;
      unsigned int          n_post    = 2;
      std::vector<Location> imperfect = {Location::north, Location::both};
      BranchLimits          limits;
      std::vector<double>   shape_eps = {0.5, 1., 1.5};
      OutputParameters      output{"output-static"};

      /// The subsections, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Cross-checks after reading (throws BadParameter); builds every
      /// dimpled reference shape, so that a bad one is refused before
      /// anything is written.
      void
      check() const;
    };

    /**
     * A static study as a library object: the bifurcation diagram of one
     * case under a uniform overpressure (doc/theory/model.md §10.1). run()
     * follows the spherical branch (reduced radial model, stability of the
     * whole shell) and switches onto its first post-buckling branches, then
     * follows the branch of each dimpled reference shape (with Defect
     * fit/Points, the defect fitted to them first), writing into
     * Output/Directory, as each branch ends, its branch-<name>.csv, the
     * shapes where it crosses the listed eps (shape-<name>-<i>.csv/.vtu,
     * shapes-<name>.pvd), its critical points (critical-points.csv) and
     * why it ended (branches.csv), and the fit (defect-fit.csv,
     * defect-fit-points.csv). Serial.
     */
    class StaticStudy
    {
    public:
      explicit StaticStudy(const StaticStudyParameters &parameters);

      /// The files run() writes in Output/Directory (patterns).
      static std::vector<std::string>
      outputs();

      /// Follow every branch. Returns false if a branch ended with a solver
      /// failure (the others are followed, every output is written).
      bool
      run() const;

    private:
      const StaticStudyParameters p;
    };
  } // namespace statics
} // namespace mbshell

#endif

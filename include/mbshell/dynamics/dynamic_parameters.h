#ifndef mbshell_dynamics_dynamic_parameters_h
#define mbshell_dynamics_dynamic_parameters_h

#include <mbshell/core/forcing.h>
#include <mbshell/core/physical_parameters.h>
#include <mbshell/core/program.h>
#include <mbshell/core/selection.h>
#include <mbshell/dynamics/postprocessor.h>
#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/flow/flow_parameters.h>
#include <mbshell/shell/contact_parameters.h>
#include <mbshell/shell/discretisation.h>
#include <mbshell/shell/law_parameters.h>
#include <mbshell/shell/reference_shape.h>
#include <mbshell/time/bdf.h>

namespace dealii
{
  class ParameterHandler;
}

namespace mbshell
{
  namespace dynamics
  {
    /// The model a dynamic run advances.
    enum class Model
    {
      automatic, // reduced for the perfect sphere, coupled otherwise
      reduced,   // the spherical Rayleigh-Plesset model
      coupled    // the axisymmetric flow coupled to the B-spline shell
    };

    /// The file format of the flow fields.
    enum class FlowFormat
    {
      vtu, // flow_NNNNN.pvtu with a .vtu per rank, flow.pvd
      hdf5 // flow_NNNNN.h5 (all ranks), flow.xdmf
    };

    /// The step-response resonance analysis (doc/resonance.md).
    struct ResonanceParameters
    {
      bool         analyse = false; // resonance.csv and spectrum.csv
      std::string  label   = "case";
      unsigned int padding = 8;  // zero padding factor of the FFT
      double       skip_us = 0.; // the record starts here (us)
    };

    /// Everything a dynamic run is built from (mbshell-dynamics' file).
    struct DynamicParameters
    {
      static const SelectionNames<Model>      model_names;
      static const SelectionNames<FlowFormat> flow_format_names;

      PhysicalParameters              physical;
      shell::ShellLawParameters       shell_laws;
      shell::ReferenceShapeParameters shape;
      shell::ShellDiscretisation      shell;
      shell::ContactParameters        contact;
      Forcing                         forcing;
      flow::ExteriorMeshParameters    mesh;
      flow::FlowParameters            flow;
      time::StepControl               steps;
      /// After check(): reduced or coupled.
      Model            model             = Model::automatic;
      double           reduced_tolerance = 1e-11;
      OutputParameters output{"output-dynamics"};
      /// Shapes, fields and progress lines, in forcing periods.
      double output_interval = 0.1;
      /// Checkpoints, in forcing periods (0: none).
      double checkpoint_interval = 1.;
      /// The liquid's fields (flow_*.vtu) at every output of a coupled run.
      bool       flow_fields = true;
      FlowFormat flow_format = FlowFormat::vtu;
      /// Output/Postprocessors: the registered postprocessors a run may add
      /// (each where it applies).
      std::vector<std::string> postprocessors =
        registered_postprocessor_names();
      ResonanceParameters resonance;

      /// Every entry of mbshell-dynamics' file, bound to the members.
      void
      add_parameters(dealii::ParameterHandler &prm);
      /// Cross-checks after reading, and Model::automatic resolved; a
      /// reduced model for a dimpled scene is refused.
      void
      check();
      /// The names (* wildcards) of what a run writes in Output/Directory.
      static std::vector<std::string>
      outputs();
      /// The model the run uses (automatic resolved from the scene).
      Model
      resolved_model() const;
    };
  } // namespace dynamics
} // namespace mbshell

#endif

// mbshell-dynamics: the response of a coated microbubble to a far-field
// pressure signal (model.md §7, §10.2-10.5). A perfectly spherical scene runs
// the reduced spherical model; a scene whose symmetry is broken runs the
// coupled flow-shell solver (dynamics::DynamicRun).

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <mbshell/core/program.h>
#include <mbshell/dynamics/dynamic_parameters.h>
#include <mbshell/dynamics/dynamic_run.h>

#include <iostream>

using namespace mbshell;

namespace
{
  class DynamicsProgram : public ProgramWith<dynamics::DynamicParameters>
  {
  public:
    bool
    can_resume() const override
    {
      return true;
    }
    void
    check_parameters() override
    {
      ProgramWith::check_parameters();
      // A refused resume writes nothing (not even parameters.prm).
      if (parameters.output.resume)
        nothing_to_run =
          dynamics::check_resumable(parameters, run_communicator());
    }
    std::vector<std::string>
    owned_outputs() const override
    {
      return dynamics::DynamicParameters::outputs();
    }
    int
    run() override
    {
      const auto &p = parameters;
      // A run killed after its last checkpoint may lack its final outputs:
      // they are made again from the checkpoint's state.
      if (nothing_to_run &&
          dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "mbshell-dynamics: the checkpoint in "
                  << p.output.directory
                  << " is at the end of Forcing/Duration in periods = "
                  << p.forcing.periods
                  << ": nothing left to run; the final outputs are written "
                     "again from it"
                  << std::endl;
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "mbshell-dynamics: "
                  << selection_name(p.model,
                                    dynamics::DynamicParameters::model_names)
                  << " solver, "
                  << selection_name(p.forcing.type, Forcing::type_names)
                  << " forcing eps = " << p.forcing.amplitude << " at "
                  << p.physical.frequency_MHz << " MHz, "
                  << (p.forcing.until_settled ? "until settled, at most " : "")
                  << p.forcing.periods << " periods" << std::endl;
      if (run_communicator() == MPI_COMM_SELF &&
          dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
        return 0;
      dynamics::DynamicRun run(p, run_communicator());
      run.add_standard_postprocessors();
      run.run();
      return 0;
    }

  private:
    /// The reduced model is serial: under mpirun rank 0 runs it alone (and
    /// writes every file once).
    MPI_Comm
    run_communicator() const
    {
      return parameters.resolved_model() == dynamics::Model::reduced ?
               MPI_COMM_SELF :
               MPI_COMM_WORLD;
    }
    /// --resume of a run whose checkpoint is at the end of its Duration.
    bool nothing_to_run = false;
  };
} // namespace

int
main(int argc, char **argv)
{
  return run_program<DynamicsProgram>("mbshell-dynamics", argc, argv);
}

// mbshell-static: bifurcation diagrams of a coated microbubble under a
// uniform overpressure P_inf = P_st (1 + eps) (doc/theory/model.md §10.1).
// One parameter file describes one case and the branches to follow
// (statics::StaticStudy).

#include <deal.II/base/mpi.h>

#include <mbshell/core/program.h>
#include <mbshell/statics/static_study.h>

#include <iostream>

using namespace mbshell;

namespace
{
  class StaticProgram : public ProgramWith<statics::StaticStudyParameters>
  {
  public:
    std::vector<std::string>
    owned_outputs() const override
    {
      return statics::StaticStudy::outputs();
    }
    int
    run() override
    {
      // The static study is serial (dense LAPACK): under mpirun rank 0
      // runs it and writes every file once; the other ranks wait.
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
        return 0;
      if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
        std::cout << "mbshell-static is serial: rank 0 runs the study, the "
                     "other ranks idle"
                  << std::endl;
      if (statics::StaticStudy(parameters).run())
        return 0;
      std::cerr << "A branch ended with a solver failure (see above); the "
                   "output written so far is kept."
                << std::endl;
      return 3;
    }
  };
} // namespace

int
main(int argc, char **argv)
{
  return run_program<StaticProgram>("mbshell-static", argc, argv);
}

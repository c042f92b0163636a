#ifndef mbshell_postprocess_flow_output_h
#define mbshell_postprocess_flow_output_h

#include <deal.II/base/data_out_base.h>
#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/navier_stokes.h>

#include <string>
#include <vector>

namespace mbshell
{
  namespace postprocess
  {
    /**
     * Velocity, pressure disturbance p - P_inf(t) (the coupled bubble's
     * pressure unknown, FlowStepData::pressure_gauge) and mesh displacement
     * on the deformed domain (the Eulerian Q2 mapping, two subdivisions per
     * cell), dimensionless (units R0, R0 omega, rho R0^2 omega^2), as
     * directory/flow_NNNNN.pvtu with one .vtu per rank. Returns the pvtu
     * file name (relative to the directory) for a PVD record.
     */
    std::string
    write_flow_fields(const flow::AxisymmetricNavierStokes        &ns,
                      const flow::MeshMotion                      &mesh,
                      const dealii::TrilinosWrappers::MPI::Vector &solution,
                      const std::string                           &directory,
                      const unsigned int                           counter);

    /**
     * The same fields as one HDF5 file of all ranks, directory/
     * flow_NNNNN.h5 (vertices shared by cells written once); its XDMF entry
     * at the given time (us) is appended to entries, and directory/
     * flow.xdmf, the run's time series of them (ParaView opens it),
     * written again.
     */
    void
    write_flow_fields_hdf5(
      const flow::AxisymmetricNavierStokes        &ns,
      const flow::MeshMotion                      &mesh,
      const dealii::TrilinosWrappers::MPI::Vector &solution,
      const std::string                           &directory,
      const unsigned int                           counter,
      const double                                 time,
      std::vector<dealii::XDMFEntry>              &entries);
  } // namespace postprocess
} // namespace mbshell

#endif

#include <deal.II/numerics/data_out.h>

#include <mbshell/postprocess/flow_output.h>

namespace mbshell
{
  namespace postprocess
  {
    using namespace dealii;

    std::string
    write_flow_fields(const flow::AxisymmetricNavierStokes &ns,
                      const flow::MeshMotion               &mesh,
                      const TrilinosWrappers::MPI::Vector  &solution,
                      const std::string                    &directory,
                      const unsigned int                    counter)
    {
      using DCI = DataComponentInterpretation::DataComponentInterpretation;
      const TrilinosWrappers::MPI::Vector fluid = ns.fluid_part(solution);
      DataOut<2>                          out;
      out.attach_triangulation(ns.dof_handler().get_triangulation());
      out.add_data_vector(
        ns.dof_handler(),
        fluid,
        std::vector<std::string>{"velocity",
                                 "velocity",
                                 "pressure_disturbance"},
        std::vector<DCI>{
          DataComponentInterpretation::component_is_part_of_vector,
          DataComponentInterpretation::component_is_part_of_vector,
          DataComponentInterpretation::component_is_scalar});
      out.add_data_vector(
        mesh.dof_handler(),
        mesh.displacement(),
        std::vector<std::string>{"mesh_displacement", "mesh_displacement"},
        std::vector<DCI>(
          2, DataComponentInterpretation::component_is_part_of_vector));
      out.build_patches(mesh.mapping(), 2, DataOut<2>::curved_inner_cells);
      return out.write_vtu_with_pvtu_record(
        directory + "/",
        "flow",
        counter,
        ns.dof_handler().get_triangulation().get_communicator(),
        5);
    }
  } // namespace postprocess
} // namespace mbshell

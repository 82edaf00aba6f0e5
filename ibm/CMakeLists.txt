# ibm: Lagrangian markers, delta kernels, direct forcing with self-scaling weights, body loads.
# Depends on flow and core.
add_library(shapeflow_ibm
  kernels/delta_kernel.cpp
  kernels/roma3.cpp
  kernels/peskin4.cpp
  kernels/hat2.cpp
  immersed_body.cpp
  marker_coupling.cpp
  direct_forcing.cpp
  coefficients.cpp
  single_particle.cpp
  shedding.cpp
)
target_link_libraries(shapeflow_ibm PUBLIC shapeflow_flow)

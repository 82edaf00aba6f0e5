// Snapshots of the flow for ParaView (NavierStokes::write_fields): the velocity interpolated to
// the cell centres, the pressure there and the vorticity from the centred velocities, in one
// HDF5 file per snapshot with an XDMF sidecar. Second order on smooth fields
// (`FieldOutput.CentredVelocityAndVorticityConvergeAtSecondOrder`).
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "core/io/hdf5_file.hpp"
#include "core/io/xdmf.hpp"
#include "core/runtime/runtime.hpp"
#include "flow/field_access.hpp"
#include "flow/grid_loops.hpp"
#include "flow/navier_stokes.hpp"

namespace shapeflow::flow {

void NavierStokes::write_fields(const std::filesystem::path& h5_path,
                                const std::string& case_text) const {
  LocalField u0(grid_.dm(), velocity_[0]), u1(grid_.dm(), velocity_[1]),
      u2(grid_.dm(), velocity_[2]);
  LocalField* u[3] = {&u0, &u1, &u2};
  for (int c = 0; c < 3; ++c) fill_boundary_ghosts(c, *u[c]);
  const LocalField p(grid_.dm(), pressure_);

  // Component c at the centre of cell n: the mean of its two faces.
  auto centred = [&](int c, std::array<int, 3> n) {
    return 0.5 * (u[c]->at(n) + u[c]->at(shifted(n, c, 1)));
  };
  // d(u_c)/dx_d at the centre of cell n: central between the neighbouring centres, one-sided on
  // the cells next to a non-periodic side.
  auto derivative = [&](int c, int d, const std::array<int, 3>& n) {
    const Axis& axis = grid_.axis(d);
    int lo = n[d] - 1, hi = n[d] + 1;
    if (!grid_.periodic(d)) {
      lo = std::max(lo, 0);
      hi = std::min(hi, grid_.cells(d) - 1);
    }
    std::array<int, 3> a = n, b = n;
    a[d] = lo;
    b[d] = hi;
    return (centred(c, b) - centred(c, a)) / (axis.centre_wrapped(hi) - axis.centre_wrapped(lo));
  };

  PetscInt xs, ys, zs, xm, ym, zm;
  PETSC_CHECK(DMDAGetCorners(grid_.dm(), &xs, &ys, &zs, &xm, &ym, &zm));
  const std::size_t owned = std::size_t(xm) * ym * zm;
  std::vector<double> velocity, pressure, vorticity;
  velocity.reserve(3 * owned);
  pressure.reserve(owned);
  vorticity.reserve(3 * owned);
  for (int k = zs; k < zs + zm; ++k)  // [z][y][x], x fastest, as the XDMF sidecar says
    for (int j = ys; j < ys + ym; ++j)
      for (int i = xs; i < xs + xm; ++i) {
        const std::array<int, 3> n{i, j, k};
        for (int c = 0; c < 3; ++c) velocity.push_back(centred(c, n));
        pressure.push_back(p.at(n));
        vorticity.push_back(derivative(2, 1, n) - derivative(1, 2, n));
        vorticity.push_back(derivative(0, 2, n) - derivative(2, 0, n));
        vorticity.push_back(derivative(1, 0, n) - derivative(0, 1, n));
      }

  Hdf5Writer h5(h5_path, grid_.comm());
  h5.attribute("time", time_);
  h5.attribute("step", double(steps_));
  if (!case_text.empty()) h5.attribute("case", case_text);
  const std::array<hsize_t, 3> global{hsize_t(grid_.cells(2)), hsize_t(grid_.cells(1)),
                                      hsize_t(grid_.cells(0))};
  const std::array<hsize_t, 3> start{hsize_t(zs), hsize_t(ys), hsize_t(xs)};
  const std::array<hsize_t, 3> count{hsize_t(zm), hsize_t(ym), hsize_t(xm)};
  h5.write_block("/velocity", global, start, count, 3, velocity);
  h5.write_block("/pressure", global, start, count, 1, pressure);
  h5.write_block("/vorticity", global, start, count, 3, vorticity);
  const char* names[3] = {"/x", "/y", "/z"};
  for (int d = 0; d < 3; ++d) {  // the cell faces, written by the first rank
    const std::vector<double>& faces = grid_.axis(d).faces();
    h5.write_rows(names[d],
                  Runtime::rank() == 0 ? std::span<const double>(faces) : std::span<const double>(),
                  1);
  }
  h5.close();
  if (Runtime::rank() != 0) return;
  std::filesystem::path xmf = h5_path;
  xmf.replace_extension(".xmf");
  write_xdmf(xmf, xdmf_rectilinear_grid(h5_path.filename().string(), "/x", "/y", "/z",
                                        grid_.cells(0) + 1, grid_.cells(1) + 1, grid_.cells(2) + 1,
                                        {{"velocity", "/velocity", 3},
                                         {"pressure", "/pressure", 1},
                                         {"vorticity", "/vorticity", 3}}));
}

}  // namespace shapeflow::flow

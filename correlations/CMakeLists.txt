# correlations: the C_D, C_L, C_T, C_R forms (one class per form), the built-in published
# correlations, the voidage laws of dense suspensions (voidage/), the table file, the tabulated
# mode and the fitting stage. Depends on core only, so that the coupled solver calls exactly the
# evaluation the fit used.
add_library(shapeflow_correlations
  form.cpp
  forms/zastawny_drag.cpp
  forms/zastawny_sin_cos.cpp
  forms/zastawny_rotation.cpp
  forms/schiller_naumann_form.cpp
  forms/stokes_sin2_drag.cpp
  correlation.cpp
  builtin.cpp
  builtin_sphere.cpp
  builtin_zastawny2012.cpp
  builtin_holzer_sommerfeld.cpp
  builtin_stokes_spheroid.cpp
  monotone_interpolation.cpp
  tabulated_coefficient.cpp
  table.cpp
  table_correlation.cpp
  range_guard.cpp
  voidage/voidage_law.cpp
  voidage/di_felice_1994.cpp
  voidage/beetstra_2007.cpp
  voidage/tenneti_2011.cpp
  voidage/ergun_wen_yu.cpp
  campaign_results.cpp
  fit_campaign.cpp
  grid_extrapolation.cpp
  fit.cpp
)
target_link_libraries(shapeflow_correlations PUBLIC shapeflow_core PRIVATE Boost::headers)

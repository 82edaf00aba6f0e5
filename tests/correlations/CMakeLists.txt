shapeflow_test(test_correlations_unit LABELS unit LIBRARIES shapeflow_correlations SOURCES
  test_form.cpp
  test_builtin_sphere.cpp
  test_builtin_zastawny2012.cpp
  test_builtin_holzer_sommerfeld.cpp
  test_builtin_stokes_spheroid.cpp
  test_monotone_interpolation.cpp
  test_tabulated_coefficient.cpp
  test_range_guard.cpp
  test_fit.cpp
  test_fit_campaign.cpp
  test_grid_extrapolation.cpp
  voidage/test_voidage_law.cpp
  voidage/test_di_felice_1994.cpp
  voidage/test_beetstra_2007.cpp
  voidage/test_tenneti_2011.cpp
  voidage/test_ergun_wen_yu.cpp)

# Table files go through parallel HDF5, which needs MPI started.
shapeflow_test(test_correlations_table LABELS unit RANKS 1 LIBRARIES shapeflow_correlations
  SOURCES test_table.cpp test_campaign_results.cpp)

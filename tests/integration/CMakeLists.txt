# End-to-end checks of the installed-style binaries, as a user runs them.
set(MRC_BIN ${CMAKE_BINARY_DIR}/bin)

add_test(NAME cli.version COMMAND mrcompare --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "mrcompare ${PROJECT_VERSION}" LABELS integration)

add_test(NAME cli.unknown_command COMMAND mrcompare frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES PASS_REGULAR_EXPRESSION "error: unknown command 'frobnicate'" LABELS integration)

add_test(NAME cli.missing_file COMMAND mrcompare info ${CMAKE_CURRENT_BINARY_DIR}/does-not-exist.ply)
set_tests_properties(cli.missing_file PROPERTIES PASS_REGULAR_EXPRESSION "does-not-exist.ply: no such file" LABELS integration)

add_test(NAME cli.demo COMMAND mrcompare demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo)
set_tests_properties(cli.demo PROPERTIES FIXTURES_SETUP demo_output
  PASS_REGULAR_EXPRESSION "splats +40000.*anisotropy.*Registration.*VALID.*error against the ground truth"
  LABELS integration)

add_test(NAME cli.plugins_listed COMMAND mrcompare plugins)
set_tests_properties(cli.plugins_listed PROPERTIES PASS_REGULAR_EXPRESSION "pts.*mrc_format_pts" LABELS integration)

add_test(NAME xr.probe COMMAND mrcompare-xr)
set_tests_properties(xr.probe PROPERTIES PASS_REGULAR_EXPRESSION "OpenXR loader API 1\\.0\\." LABELS integration)

# No binary or library we build may load Qt 5 (the trap of PCL's CMake package config).
add_test(NAME build.no_qt5_linked
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.cmake)
set_tests_properties(build.no_qt5_linked PROPERTIES LABELS integration)

# Every message in every .ts file has a translation (none unfinished or empty).
add_test(NAME translations.complete
  COMMAND ${CMAKE_COMMAND} -DTS_DIR=${PROJECT_SOURCE_DIR}/translations -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
set_tests_properties(translations.complete PROPERTIES LABELS integration)

# The simulated depth scanner on the shared Cornell box (millimetres, scaled to metres).
get_filename_component(MRC_SHARED ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
if(EXISTS ${MRC_SHARED}/meshes/tinyobjloader-cornell_box.obj)
  add_test(NAME cli.scan_sim COMMAND mrcompare scan-sim ${MRC_SHARED}/meshes/tinyobjloader-cornell_box.obj
           --duration 3 --out ${CMAKE_CURRENT_BINARY_DIR}/cornell-scan.ply)
  set_tests_properties(cli.scan_sim PROPERTIES PASS_REGULAR_EXPRESSION "scans, [0-9]+ rays, [1-9][0-9]+ points" LABELS integration)
endif()

# The controlled benchmark's quick run (about 10 s here), then its report checked.
add_test(NAME cli.bench_controlled_quick
         COMMAND mrcompare bench controlled --quick --out ${CMAKE_CURRENT_BINARY_DIR}/controlled-quick)
set_tests_properties(cli.bench_controlled_quick PROPERTIES
  PASS_REGULAR_EXPRESSION "With radius crop \\+ density filters.*Total.*Without filters.*Tau sweep.*Report written"
  FIXTURES_SETUP controlled_quick LABELS integration TIMEOUT 120)
add_test(NAME cli.bench_controlled_quick_report
  COMMAND ${CMAKE_COMMAND} -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/controlled-quick -P ${CMAKE_CURRENT_SOURCE_DIR}/check_controlled_quick.cmake)
set_tests_properties(cli.bench_controlled_quick_report PROPERTIES FIXTURES_REQUIRED controlled_quick LABELS integration)
add_test(NAME cli.bench_controlled_rerun
         COMMAND mrcompare bench controlled --rerun ${CMAKE_CURRENT_BINARY_DIR}/controlled-quick/runs/closet-s1-mcmc-tls+vgicp-filters-tau1.json)
set_tests_properties(cli.bench_controlled_rerun PROPERTIES
  PASS_REGULAR_EXPRESSION "\"method\": \"tls\\+vgicp\".*\"success\": true"
  FIXTURES_REQUIRED controlled_quick LABELS integration)
add_test(NAME cli.bench_controlled_bad_scene COMMAND mrcompare bench controlled --scenes attic --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(cli.bench_controlled_bad_scene PROPERTIES PASS_REGULAR_EXPRESSION "unknown scene 'attic'" LABELS integration)

# Rendering a shared 3DGS file on the headless GL path and on the CPU reference.
if(EXISTS ${MRC_SHARED}/gaussians/biker.spz)
  add_test(NAME cli.render_gl COMMAND mrcompare render ${MRC_SHARED}/gaussians/biker.spz --size 320x240
           --out ${CMAKE_CURRENT_BINARY_DIR}/biker-gl.png)
  set_tests_properties(cli.render_gl PROPERTIES PASS_REGULAR_EXPRESSION "152746 splats\\) rendered at 320x240 on .*biker-gl.png"
                       LABELS integration)
  add_test(NAME cli.render_cpu COMMAND mrcompare render ${MRC_SHARED}/gaussians/biker.spz --size 320x240 --cpu --mode rho
           --out ${CMAKE_CURRENT_BINARY_DIR}/biker-cpu.png)
  set_tests_properties(cli.render_cpu PROPERTIES PASS_REGULAR_EXPRESSION "on CPU reference" LABELS integration)
endif()
add_test(NAME cli.render_bad_size COMMAND mrcompare render nothing.ply --size 0x5 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
set_tests_properties(cli.render_bad_size PROPERTIES PASS_REGULAR_EXPRESSION "--size must be WIDTHxHEIGHT" LABELS integration)
# The 3D Slider on the desktop: the demo's reconstruction placed by its registration, the scan
# revealed through a hemisphere.
set(MRC_DEMO_OUT ${CMAKE_CURRENT_BINARY_DIR}/demo)
add_test(NAME cli.render_slider
  COMMAND mrcompare render ${MRC_DEMO_OUT}/reconstruction.ply --transform ${MRC_DEMO_OUT}/registration.json
          --reveal ${MRC_DEMO_OUT}/scan.ply --slider 2,1.3,1.5,0.9 --size 160x120 --out ${CMAKE_CURRENT_BINARY_DIR}/slider.png)
set_tests_properties(cli.render_slider PROPERTIES PASS_REGULAR_EXPRESSION "40000 splats\\) rendered at 160x120"
                     FIXTURES_REQUIRED demo_output LABELS integration)
add_test(NAME cli.render_reveal_needs_slider COMMAND mrcompare render a.ply --reveal b.ply --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
set_tests_properties(cli.render_reveal_needs_slider PROPERTIES PASS_REGULAR_EXPRESSION "--reveal needs --slider" LABELS integration)
# Where EGL finds no driver, one 3DGS file falls back to the CPU reference with a warning.
if(EXISTS ${MRC_SHARED}/gaussians/splatapult-test.ply)
  add_test(NAME cli.render_without_gl_falls_back
           COMMAND ${CMAKE_COMMAND} -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json
                   $<TARGET_FILE:mrcompare> render ${MRC_SHARED}/gaussians/splatapult-test.ply --size 64x48
                   --out ${CMAKE_CURRENT_BINARY_DIR}/fallback.png)
  set_tests_properties(cli.render_without_gl_falls_back PROPERTIES
                       PASS_REGULAR_EXPRESSION "using the CPU reference renderer.*on CPU reference|on CPU reference.*using the CPU reference renderer"
                       LABELS integration)
endif()
# A scene JSON (the project's scene form): its assets, relative to the JSON, with their transforms.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render-scene.json [=[
{"assets": [
  {"name": "recon", "path": "demo/reconstruction.ply", "kind": "gaussian_cloud", "units": "m",
   "import_transform": {"matrix_row_major": [[1,0,0,0.5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}},
  {"name": "scan", "path": "demo/scan.ply", "kind": "point_cloud", "units": "m"}]}
]=])
add_test(NAME cli.render_scene COMMAND mrcompare render ${CMAKE_CURRENT_BINARY_DIR}/render-scene.json --size 120x90
         --out ${CMAKE_CURRENT_BINARY_DIR}/scene.png)
set_tests_properties(cli.render_scene PROPERTIES PASS_REGULAR_EXPRESSION "40000 splats\\) rendered at 120x90"
                     FIXTURES_REQUIRED demo_output LABELS integration)

# The registration report from the command line, without a window: HTML with its pictures, and the
# PDF (three pages: summary with the overlay, residuals and convergence, parameters).
add_test(NAME cli.report
  COMMAND mrcompare report ${MRC_DEMO_OUT}/registration.json --html ${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.html
          --pdf ${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.pdf --size 800x600)
set_tests_properties(cli.report PROPERTIES PASS_REGULAR_EXPRESSION "report: .*demo-report.html \\(4 pictures\\), .*demo-report.pdf"
                     FIXTURES_REQUIRED demo_output FIXTURES_SETUP demo_report LABELS integration)
add_test(NAME cli.report_pdf_pages
  COMMAND ${CMAKE_COMMAND} -DPDF=${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.pdf -DPAGES=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pdf.cmake)
set_tests_properties(cli.report_pdf_pages PROPERTIES FIXTURES_REQUIRED demo_report LABELS integration)
add_test(NAME cli.report_not_a_result COMMAND mrcompare report ${MRC_DEMO_OUT}/ground_truth.json --html ${CMAKE_CURRENT_BINARY_DIR}/report/x.html)
set_tests_properties(cli.report_not_a_result PROPERTIES PASS_REGULAR_EXPRESSION "registration result document"
                     FIXTURES_REQUIRED demo_output LABELS integration)

# Every tr() string in the code is in the .ts files (a new string left out would reach users in English).
find_package(Qt6 6.4 COMPONENTS LinguistTools)
if(TARGET Qt6::lupdate)
  add_test(NAME translations.up_to_date
    COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate> -DGENERATOR=${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake
            -DPROJECT_IN=${CMAKE_BINARY_DIR}/studio/.lupdate/mrc_studio_app_project.cmake
            -DTS=${PROJECT_SOURCE_DIR}/translations/mrcompare_de.ts -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ts-check
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations_current.cmake)
  set_tests_properties(translations.up_to_date PROPERTIES LABELS integration)
endif()

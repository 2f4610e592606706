# End-to-end checks of the installed-style binaries, as a user runs them.
set(MRC_BIN ${CMAKE_BINARY_DIR}/bin)
get_filename_component(MRC_SHARED ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# mrc_cli_test(NAME n COMMAND <args> [EXIT code] [MATCH regex] [REJECT regex] [NEEDS files]
#              [ENV N=V...] [PROPERTIES ...]): the command's exit code is checked (0 unless EXIT says
# otherwise), its output must match MATCH and must not match REJECT (run_cli.cmake). A file in
# NEEDS that is absent at run time skips the test with a message, so a test never vanishes.
function(mrc_cli_test)
  cmake_parse_arguments(PARSE_ARGV 0 T "" "NAME;EXIT;MATCH;REJECT" "COMMAND;NEEDS;ENV;PROPERTIES")
  set(args)
  if(DEFINED T_EXIT)
    list(APPEND args -DEXPECT_EXIT=${T_EXIT})
  endif()
  if(DEFINED T_MATCH)
    list(APPEND args "-DMATCH=${T_MATCH}")
  endif()
  if(DEFINED T_REJECT)
    list(APPEND args "-DREJECT=${T_REJECT}")
  endif()
  if(T_NEEDS)
    list(JOIN T_NEEDS "|" needs)
    list(APPEND args "-DNEEDS=${needs}")
  endif()
  if(T_ENV)
    list(JOIN T_ENV "|" env)
    list(APPEND args "-DENV=${env}")
  endif()
  add_test(NAME ${T_NAME} COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_cli.cmake -- ${T_COMMAND})
  set_tests_properties(${T_NAME} PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "MRC-SKIPPED" ${T_PROPERTIES})
endfunction()
set(MRC $<TARGET_FILE:mrcompare>)

mrc_cli_test(NAME cli.version COMMAND ${MRC} --version MATCH "mrcompare ${PROJECT_VERSION}")

mrc_cli_test(NAME cli.unknown_command COMMAND ${MRC} frobnicate EXIT 2 MATCH "error: unknown command 'frobnicate'")

mrc_cli_test(NAME cli.missing_file COMMAND ${MRC} info ${CMAKE_CURRENT_BINARY_DIR}/does-not-exist.ply EXIT 1
             MATCH "does-not-exist.ply: no such file")

# "VALID" as the verdict's own word (not the tail of "INVALID" or a later line), and exit 0.
mrc_cli_test(NAME cli.demo COMMAND ${MRC} demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo
             MATCH "splats +40000.*anisotropy.*Registration[^\n]*\\): VALID\n.*error against the ground truth"
             PROPERTIES FIXTURES_SETUP demo_output)

mrc_cli_test(NAME cli.plugins_listed COMMAND ${MRC} plugins MATCH "pts.*mrc_format_pts")

mrc_cli_test(NAME xr.probe COMMAND $<TARGET_FILE:mrcompare-xr> MATCH "OpenXR loader API 1\\.0\\.")
mrc_cli_test(NAME xr.unknown_argument COMMAND $<TARGET_FILE:mrcompare-xr> --no-such-flag EXIT 2 MATCH "mrcompare-xr: error: .*no-such-flag")
# The studio's --help needs no display (it aborted with exit 134 without one).
mrc_cli_test(NAME studio.help_without_display COMMAND env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:mrcompare-studio> --help
             MATCH "Usage: .*mrcompare-studio.*--screenshot")

# No binary or library we build may load Qt 5 (the trap of PCL's CMake package config).
add_test(NAME build.no_qt5_linked
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_qt5.cmake)
set_tests_properties(build.no_qt5_linked PROPERTIES LABELS integration)

# Every message in every .ts file has a translation (none unfinished or empty).
add_test(NAME translations.complete
  COMMAND ${CMAKE_COMMAND} -DTS_DIR=${PROJECT_SOURCE_DIR}/translations -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
set_tests_properties(translations.complete PROPERTIES LABELS integration)

# The simulated depth scanner on the shared Cornell box (millimetres, scaled to metres).
mrc_cli_test(NAME cli.scan_sim COMMAND ${MRC} scan-sim ${MRC_SHARED}/meshes/tinyobjloader-cornell_box.obj
             --duration 3 --out ${CMAKE_CURRENT_BINARY_DIR}/cornell-scan.ply
             NEEDS ${MRC_SHARED}/meshes/tinyobjloader-cornell_box.obj MATCH "scans, [0-9]+ rays, [1-9][0-9]+ points")

# The controlled benchmark's quick run (about 10 s here), then its report checked. With the
# pipeline's retries, as the studio registers: the standard-3DGS model's needles cost the office's
# first attempt its clique (12, invalid), and the retry registers it (1.1 cm).
mrc_cli_test(NAME cli.bench_controlled_quick
             COMMAND ${MRC} bench controlled --quick --retry --out ${CMAKE_CURRENT_BINARY_DIR}/controlled-quick
             MATCH "With radius crop \\+ density filters.*Total.*Without filters.*Tau sweep.*Report written"
             PROPERTIES FIXTURES_SETUP controlled_quick TIMEOUT 120)
add_test(NAME cli.bench_controlled_quick_report
  COMMAND ${CMAKE_COMMAND} -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/controlled-quick -P ${CMAKE_CURRENT_SOURCE_DIR}/check_controlled_quick.cmake)
set_tests_properties(cli.bench_controlled_quick_report PROPERTIES FIXTURES_REQUIRED controlled_quick LABELS integration)
mrc_cli_test(NAME cli.bench_controlled_rerun
             COMMAND ${MRC} bench controlled --rerun ${CMAKE_CURRENT_BINARY_DIR}/controlled-quick/runs/closet-s1-mcmc-tls+vgicp-filters-tau1.json
             MATCH "\"method\": \"tls\\+vgicp\".*\"success\": true" PROPERTIES FIXTURES_REQUIRED controlled_quick)
mrc_cli_test(NAME cli.bench_controlled_bad_scene COMMAND ${MRC} bench controlled --scenes attic --out ${CMAKE_CURRENT_BINARY_DIR}/bad
             EXIT 2 MATCH "unknown scene 'attic'")

# Rendering a shared 3DGS file on the headless GL path (which must not quietly become the CPU
# reference) and on the CPU reference.
mrc_cli_test(NAME cli.render_gl COMMAND ${MRC} render ${MRC_SHARED}/gaussians/biker.spz --size 320x240
             --out ${CMAKE_CURRENT_BINARY_DIR}/biker-gl.png NEEDS ${MRC_SHARED}/gaussians/biker.spz
             MATCH "152746 splats\\) rendered at 320x240 on [^\n]*biker-gl.png" REJECT "CPU reference")
mrc_cli_test(NAME cli.render_cpu COMMAND ${MRC} render ${MRC_SHARED}/gaussians/biker.spz --size 320x240 --cpu --mode rho
             --out ${CMAKE_CURRENT_BINARY_DIR}/biker-cpu.png NEEDS ${MRC_SHARED}/gaussians/biker.spz
             MATCH "152746 splats\\) rendered at 320x240 on CPU reference")
mrc_cli_test(NAME cli.render_bad_size COMMAND ${MRC} render nothing.ply --size 0x5 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png
             EXIT 2 MATCH "--size must be WIDTHxHEIGHT")
# The 3D Slider on the desktop: the demo's reconstruction placed by its registration, the scan
# revealed through a hemisphere.
set(MRC_DEMO_OUT ${CMAKE_CURRENT_BINARY_DIR}/demo)
mrc_cli_test(NAME cli.render_slider
             COMMAND ${MRC} render ${MRC_DEMO_OUT}/reconstruction.ply --transform ${MRC_DEMO_OUT}/registration.json
                     --reveal ${MRC_DEMO_OUT}/scan.ply --slider 2,1.3,1.5,0.9 --size 160x120 --out ${CMAKE_CURRENT_BINARY_DIR}/slider.png
             MATCH "40000 splats, 60000 points\\) rendered at 160x120" PROPERTIES FIXTURES_REQUIRED demo_output)
mrc_cli_test(NAME cli.render_reveal_needs_slider COMMAND ${MRC} render a.ply --reveal b.ply --out ${CMAKE_CURRENT_BINARY_DIR}/x.png
             EXIT 2 MATCH "--reveal needs --slider")
# Where EGL finds no driver, one 3DGS file falls back to the CPU reference with a warning.
mrc_cli_test(NAME cli.render_without_gl_falls_back
             COMMAND ${MRC} render ${MRC_SHARED}/gaussians/splatapult-test.ply --size 64x48 --out ${CMAKE_CURRENT_BINARY_DIR}/fallback.png
             ENV __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json NEEDS ${MRC_SHARED}/gaussians/splatapult-test.ply
             MATCH "using the CPU reference renderer.*on CPU reference|on CPU reference.*using the CPU reference renderer")
# A scene JSON (the project's scene form): its assets, relative to the JSON, with their transforms.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/render-scene.json [=[
{"assets": [
  {"name": "recon", "path": "demo/reconstruction.ply", "kind": "gaussian_cloud", "units": "m",
   "import_transform": {"matrix_row_major": [[1,0,0,0.5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}},
  {"name": "scan", "path": "demo/scan.ply", "kind": "point_cloud", "units": "m"}]}
]=])
mrc_cli_test(NAME cli.render_scene COMMAND ${MRC} render ${CMAKE_CURRENT_BINARY_DIR}/render-scene.json --size 120x90
             --out ${CMAKE_CURRENT_BINARY_DIR}/scene.png MATCH "40000 splats, 60000 points\\) rendered at 120x90"
             PROPERTIES FIXTURES_REQUIRED demo_output)

# The registration report from the command line, without a window: HTML with its pictures, and the
# PDF (three pages: summary with the overlay, residuals and convergence, parameters).
mrc_cli_test(NAME cli.report
             COMMAND ${MRC} report ${MRC_DEMO_OUT}/registration.json --html ${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.html
                     --pdf ${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.pdf --size 800x600
             MATCH "report: .*demo-report.html \\(5 pictures\\), .*demo-report.pdf"
             PROPERTIES FIXTURES_REQUIRED demo_output FIXTURES_SETUP demo_report)
add_test(NAME cli.report_pdf_pages
  COMMAND ${CMAKE_COMMAND} -DPDF=${CMAKE_CURRENT_BINARY_DIR}/report/demo-report.pdf -DPAGES=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pdf.cmake)
set_tests_properties(cli.report_pdf_pages PROPERTIES FIXTURES_REQUIRED demo_report LABELS integration)
mrc_cli_test(NAME cli.report_not_a_result COMMAND ${MRC} report ${MRC_DEMO_OUT}/ground_truth.json --html ${CMAKE_CURRENT_BINARY_DIR}/report/x.html
             EXIT 1 MATCH "ground_truth.json: not a registration result document" PROPERTIES FIXTURES_REQUIRED demo_output)

# The study report on a simulated study, from the command line: simulate (again: a simulated study
# may be made again over itself), report with the PDF, whose pages render; and a study with
# answers that the simulator did not make is never replaced.
set(MRC_STUDY_DIR ${CMAKE_CURRENT_BINARY_DIR}/study)
file(MAKE_DIRECTORY ${MRC_STUDY_DIR})
mrc_cli_test(NAME cli.study_simulate COMMAND ${MRC} study simulate --out ${MRC_STUDY_DIR}/simulated.mrcstudy --participants 12 --rooms office,lab
             MATCH "12 simulated participants, 5 reconstructions, 2 rooms, [0-9]+ answers \\(seed 1\\)" PROPERTIES FIXTURES_SETUP simulated_study)
mrc_cli_test(NAME cli.study_report_pdf
             COMMAND ${MRC} study report ${MRC_STUDY_DIR}/simulated.mrcstudy --html ${MRC_STUDY_DIR}/report.html --pdf ${MRC_STUDY_DIR}/report.pdf
             MATCH "report: .*report.html \\(36 of 36 models fitted, 12 figures\\), .*report.pdf"
             PROPERTIES FIXTURES_REQUIRED simulated_study FIXTURES_SETUP study_report)
add_test(NAME cli.study_report_pdf_pages
  COMMAND ${CMAKE_COMMAND} -DPDF=${MRC_STUDY_DIR}/report.pdf -DMIN_PAGES=8 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pdf.cmake)
set_tests_properties(cli.study_report_pdf_pages PROPERTIES FIXTURES_REQUIRED study_report LABELS integration)

# eval visual on the shared reference photos: FLIP's own value for the pair, the table, and a
# render without its image named.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/eval/images ${CMAKE_CURRENT_BINARY_DIR}/eval/renders)
if(EXISTS ${MRC_SHARED}/images/metrics/camera.png)  # else the test below skips, saying so
  file(COPY_FILE ${MRC_SHARED}/images/metrics/camera.png ${CMAKE_CURRENT_BINARY_DIR}/eval/images/view1.png ONLY_IF_DIFFERENT)
  file(COPY_FILE ${MRC_SHARED}/images/metrics/camera_A.png ${CMAKE_CURRENT_BINARY_DIR}/eval/renders/view1.png ONLY_IF_DIFFERENT)
  file(COPY_FILE ${MRC_SHARED}/images/metrics/camera_B.png ${CMAKE_CURRENT_BINARY_DIR}/eval/renders/view2.png ONLY_IF_DIFFERENT)
endif()
mrc_cli_test(NAME cli.eval_visual
             COMMAND ${MRC} eval visual --renders sample=${CMAKE_CURRENT_BINARY_DIR}/eval/renders --images ${CMAKE_CURRENT_BINARY_DIR}/eval/images
                     --out ${CMAKE_CURRENT_BINARY_DIR}/eval/out
             MATCH "\\| sample \\| 1 \\| 24.48 ± 0.00 \\| 0.9159 ± 0.0000 \\| 0.9807 ± 0.0000 \\| 0.1769 ± 0.0000 \\|.*1 view compared, 1 problem .*view2.png: no image named view2"
             NEEDS ${MRC_SHARED}/images/metrics/camera.png)
mrc_cli_test(NAME cli.eval_visual_no_images COMMAND ${MRC} eval visual --renders ${CMAKE_CURRENT_BINARY_DIR}/eval/renders
             --images ${CMAKE_CURRENT_BINARY_DIR}/eval/missing --out ${CMAKE_CURRENT_BINARY_DIR}/eval/out2 EXIT 1 MATCH "eval/missing: not a folder of images")

# A singular design (wine's bottles are nested in temp) is refused, naming the file and the column.
mrc_cli_test(NAME cli.study_fit_singular_design
             COMMAND ${MRC} study fit ${MRC_SHARED}/study/wine.csv --response rating --fixed temp,bottle --random judge
             EXIT 2 MATCH "wine.csv: rating ~ temp \\+ bottle \\+ \\(1\\|judge\\): the design is singular: the coefficient bottle8"
             NEEDS ${MRC_SHARED}/study/wine.csv)

# Every tr() string in the code is in the .ts files (a new string left out would reach users in English).
# Without lupdate (qt6-l10n-tools, which ./mrc installs) it is registered all the same and skips.
find_package(Qt6 6.4 COMPONENTS LinguistTools)
if(TARGET Qt6::lupdate)
  set(MRC_LUPDATE $<TARGET_FILE:Qt6::lupdate>)
else()
  set(MRC_LUPDATE lupdate-not-found)
endif()
add_test(NAME translations.up_to_date
  COMMAND ${CMAKE_COMMAND} -DLUPDATE=${MRC_LUPDATE} -DALIASES=${MRC_LUPDATE_ALIASES} -DGENERATOR=${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake
          -DPROJECT_IN=${CMAKE_BINARY_DIR}/studio/.lupdate/mrc_studio_app_project.cmake
          -DTS=${PROJECT_SOURCE_DIR}/translations/mrcompare_de.ts -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ts-check
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations_current.cmake)
set_tests_properties(translations.up_to_date PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "MRC-SKIPPED")

# The controlled benchmark's sweep on a single-node Slurm started for the test (about 30 s).
add_test(NAME integration.slurm_sweep
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.sh $<TARGET_FILE:mrcompare> ${CMAKE_CURRENT_BINARY_DIR}/tmp/slurm)
set_tests_properties(integration.slurm_sweep PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "MRC-SKIPPED" TIMEOUT 360)

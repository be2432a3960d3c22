# The browser playground (docs/web.md). web.site runs scripts/web.sh: the compiler built to
# WebAssembly, the page bundled, the example light fields made by this build's lsfield. Then
# web.browser drives the page in headless Chromium and compares every example with this build's
# lsrender (web/tests/browser.test.mjs). It skips (exit 77) only where Chromium cannot start.
find_program(LIGHTSHOP_NODE node)
find_program(LIGHTSHOP_EMCC emcc)
if(NOT LIGHTSHOP_NODE OR NOT LIGHTSHOP_EMCC)
  message(STATUS "web tests skipped: node or emcc not found (scripts/install-deps.sh installs emscripten)")
  return()
endif()
set(site ${CMAKE_BINARY_DIR}/web)
add_test(NAME web.site
         COMMAND ${CMAKE_COMMAND} -E env LSFIELD=$<TARGET_FILE:lsfield> WEB_OUT=${site}
                 WASM_BUILD=${CMAKE_BINARY_DIR}/wasm ${PROJECT_SOURCE_DIR}/scripts/web.sh)
set_tests_properties(web.site PROPERTIES FIXTURES_SETUP web_site TIMEOUT 1200)
add_test(NAME web.browser
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/browser.test.mjs ${site}
                 $<TARGET_FILE:lsrender> $<TARGET_FILE:lsfield> ${CMAKE_BINARY_DIR}/web-test)
set_tests_properties(web.browser PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 900)
# The panel render against the vendor's interleaving: @lookingglass/webxr's lenticular shader (a
# development dependency of the page, installed by web.site's npm ci) on LightShop's quilt, in
# headless Chromium, against lsrender --display (docs/quilts.md, "Against the vendor's quilt shader").
add_test(NAME web.display
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/display.test.mjs $<TARGET_FILE:lsrender>
                 ${PROJECT_SOURCE_DIR}/tests/data/display/visual.json ${PROJECT_SOURCE_DIR}/tests/data/display/scene.toml
                 ${PROJECT_SOURCE_DIR}/tests/data/display/spheres.lsl ${CMAKE_BINARY_DIR}/web-display-test)
set_tests_properties(web.display PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
# The page's WebM recording: the button, the download parsed as EBML (docs/web.md, "Record WebM").
add_test(NAME web.record
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/record.test.mjs ${site} ${CMAKE_BINARY_DIR}/web-record-test)
set_tests_properties(web.record PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 300)
# Click to focus in the page and LiSampleDepth there, on synth refocus's cards, against their exact
# depths and lsrender --focus-at (docs/web.md, "Click to focus").
add_test(NAME web.focus
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/focus.test.mjs ${site} $<TARGET_FILE:lsfield>
                 $<TARGET_FILE:lsrender> ${CMAKE_BINARY_DIR}/web-focus-test)
set_tests_properties(web.focus PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
# The page's type check against drift from the C++ (docs/web.md, "Types"): uses of the module that
# disagree with web/wasm/exports.def or the shapes of what it returns are refused by tsc, each at
# its line, against the declarations web.site's wasm build generated (web/tests/types.test.mjs).
add_test(NAME web.types
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/types.test.mjs ${CMAKE_BINARY_DIR}/wasm
                 ${CMAKE_BINARY_DIR}/web-types-test)
set_tests_properties(web.types PROPERTIES FIXTURES_REQUIRED web_site TIMEOUT 120)
# The page's panel render against lsrender --display on the same scene, program and calibration,
# and bad calibrations refused with lsrender's words (docs/web.md, "Panel render").
add_test(NAME web.panel
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/panel.test.mjs ${site} $<TARGET_FILE:lsrender>
                 ${PROJECT_SOURCE_DIR}/tests/data/display/visual.json ${PROJECT_SOURCE_DIR}/tests/data/display/scene.toml
                 ${PROJECT_SOURCE_DIR}/tests/data/display/spheres.lsl ${CMAKE_BINARY_DIR}/web-panel-test)
set_tests_properties(web.panel PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
# The page playing a scene's tracks: frame t against lsrender --time t and --frames N-N
# (docs/web.md, "Tracks").
add_test(NAME web.tracks
         COMMAND ${LIGHTSHOP_NODE} ${PROJECT_SOURCE_DIR}/web/tests/tracks.test.mjs ${site} $<TARGET_FILE:lsfield>
                 $<TARGET_FILE:lsrender> ${CMAKE_BINARY_DIR}/web-tracks-test)
set_tests_properties(web.tracks PROPERTIES FIXTURES_REQUIRED web_site SKIP_RETURN_CODE 77 TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")

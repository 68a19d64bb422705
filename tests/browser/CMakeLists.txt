# The real-browser test of `rubble view` (label `browser`): Debian's headless Chromium driven by
# playwright-core (tests/browser/package-lock.json; scripts/setup.sh installs both). A missing
# browser or node_modules fails the test with the reason: it is never skipped.
set(browser_dir "${CMAKE_BINARY_DIR}/browser_test")
add_test(NAME browser.fixture_run
  COMMAND $<TARGET_FILE:rubble> run ${CMAKE_SOURCE_DIR}/assets/scenes/reference.toml --quakes 4
          --out ${browser_dir}/run --frames-quakes 2 --frames-every 0.5s --force)
set_tests_properties(browser.fixture_run PROPERTIES FIXTURES_SETUP browser_run LABELS browser)
add_test(NAME browser.view_page
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/view_page_test.mjs $<TARGET_FILE:rubble>
          ${browser_dir}/run ${browser_dir}/shots ${CMAKE_SOURCE_DIR}/assets)
set_tests_properties(browser.view_page PROPERTIES FIXTURES_REQUIRED browser_run LABELS browser
                     TIMEOUT 180)

# The dashboard's assets: the hand-written page (web/src) plus Chart.js, installed from the npm
# registry with `npm ci` from the committed package.json and package-lock.json (so every
# build gets the same version). The result is ${CMAKE_BINARY_DIR}/share/sprung/web (the
# same layout relative to the binaries as an installed tree), where
# sprung-coordinator (--web-root) and `sprung report` look first (docs/dashboard.md).
find_program(SPRUNG_NPM npm)
set(SPRUNG_WEB_OUT ${CMAKE_BINARY_DIR}/share/sprung/web)
set(SPRUNG_WEB_NPM ${CMAKE_BINARY_DIR}/web-npm)
file(GLOB SPRUNG_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
set(SPRUNG_CHART_JS ${SPRUNG_WEB_NPM}/node_modules/chart.js/dist/chart.umd.js)

if(SPRUNG_NPM)
  add_custom_command(
    OUTPUT ${SPRUNG_CHART_JS}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SPRUNG_WEB_NPM}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
      ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${SPRUNG_WEB_NPM}/
    COMMAND ${SPRUNG_NPM} ci --prefix ${SPRUNG_WEB_NPM} --omit=dev --no-audit --no-fund
      --loglevel=error
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "npm ci (web/package-lock.json): Chart.js for the dashboard")
else()
  message(WARNING "npm not found: the dashboard target sprung_web cannot be built "
                  "(install nodejs and npm, see docs/dashboard.md)")
  add_custom_command(OUTPUT ${SPRUNG_CHART_JS}
    COMMAND ${CMAKE_COMMAND} -E echo "sprung_web: npm is required" COMMAND false)
endif()

add_custom_command(
  OUTPUT ${SPRUNG_WEB_OUT}/vendor/chart.umd.js ${SPRUNG_WEB_OUT}/index.html
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SPRUNG_WEB_OUT}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${SPRUNG_WEB_SOURCES} ${SPRUNG_WEB_OUT}/
  COMMAND ${CMAKE_COMMAND} -E copy ${SPRUNG_CHART_JS} ${SPRUNG_WEB_OUT}/vendor/chart.umd.js
  COMMAND ${CMAKE_COMMAND} -E copy ${SPRUNG_WEB_NPM}/node_modules/chart.js/LICENSE.md
    ${SPRUNG_WEB_OUT}/vendor/chart.js-LICENSE.md
  DEPENDS ${SPRUNG_WEB_SOURCES} ${SPRUNG_CHART_JS}
  COMMENT "dashboard assets -> ${SPRUNG_WEB_OUT}")
add_custom_target(sprung_web ALL DEPENDS ${SPRUNG_WEB_OUT}/vendor/chart.umd.js
  ${SPRUNG_WEB_OUT}/index.html)

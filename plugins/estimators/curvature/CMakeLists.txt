# Both curvature estimators live in one library, so the process holds one copy of Ceres (static
# libceres.a, reached only through haptex::estimation, which keeps it private; the plugin's own
# source includes no Ceres header). --exclude-libs keeps the static libraries' symbols out of the
# plugin's exports: only haptex_plugin_entry is visible.
haptex_add_plugin(curvature_estimators SOURCES curvature_estimators.cc)
target_link_libraries(curvature_estimators PRIVATE haptex::estimation)
target_link_options(curvature_estimators PRIVATE -Wl,--exclude-libs,ALL)

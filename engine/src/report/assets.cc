// The reports' page frame: CSS and the scripts, kept as raw string literals in the *.js.inc files
// beside this one (included here, so the build has no extra step and the page needs no files).
#include "report/report.h"

#include "report/html.h"

#include <cstdlib>
#include <cstdio>
#include <string>

namespace haptex::report {

namespace {

const char kCss[] = R"CSS(
:root {
  --left: #0b63b0; --left-light: #cfe0f3; --right: #c4501b; --right-light: #f6d9c8;
  --palm: #8a8a8a; --object: #2b2b2b; --model: #6b3fa0; --ink: #1d1d1d; --muted: #666;
  --grid: #e6e6e6; --card: #ffffff; --bg: #f3f3f0; --accent: #2a6f97;
}
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--ink);
  font: 14px/1.45 "DejaVu Sans", "Helvetica Neue", Helvetica, Arial, sans-serif; }
header.page { background: var(--card); padding: 18px 32px 12px; border-bottom: 1px solid #d8d8d3; }
header .title { display: flex; align-items: center; gap: 14px; flex-wrap: wrap; }
h1 { font-size: 24px; margin: 0; font-weight: 600; }
h2 { font-size: 18px; margin: 0 0 10px; font-weight: 600; }
h3 { font-size: 14px; margin: 6px 0; font-weight: 600; }
.desc { margin: 6px 0 2px; font-size: 15px; }
.reason { margin: 2px 0; color: var(--muted); }
.meta { margin: 4px 0 0; color: var(--muted); font-size: 13px; }
code { font-family: "DejaVu Sans Mono", Menlo, monospace; font-size: 12.5px; }
.badge { display: inline-block; padding: 2px 10px; border-radius: 10px; font-size: 13px; font-weight: 600;
  background: #ddd; color: #333; }
.status-completed { background: #d8efdc; color: #1b5e20; }
.status-terminated { background: #fdf0cf; color: #7a5200; }
.status-failed, .status-interrupted { background: #f8d7d5; color: #9b1c1c; }
nav { position: sticky; top: 0; z-index: 5; background: #fbfbf9; border-bottom: 1px solid #ddd;
  padding: 6px 32px; display: flex; gap: 18px; flex-wrap: wrap; }
nav a { color: var(--accent); text-decoration: none; font-size: 13px; }
main { padding: 16px 32px 32px; max-width: 1400px; }
section { background: var(--card); border: 1px solid #dcdcd6; border-radius: 6px; padding: 16px 18px;
  margin: 0 0 16px; }
.caption { color: var(--muted); margin: -4px 0 10px; font-size: 13px; }
.warnings { background: #fff8e5; border: 1px solid #efd9a0; border-radius: 6px; padding: 8px 14px; margin-bottom: 16px; }
.warnings ul { margin: 4px 0; padding-left: 20px; }
.note { background: #f4f6f8; border-left: 3px solid #9bb; padding: 8px 12px; color: #333; margin: 8px 0; }
.cards { display: flex; flex-wrap: wrap; gap: 10px; margin-bottom: 10px; }
.card { border: 1px solid #e0e0da; border-radius: 6px; padding: 8px 12px; min-width: 150px; background: #fcfcfb; }
.card .v { font-size: 19px; font-weight: 600; }
.card .k { font-size: 12px; color: var(--muted); }
table { border-collapse: collapse; font-size: 13px; }
th, td { border-bottom: 1px solid #eee; padding: 3px 10px 3px 4px; text-align: left; vertical-align: top; }
th { background: #f7f7f4; font-weight: 600; position: sticky; top: 0; }
table.metrics td:nth-child(2) { font-variant-numeric: tabular-nums; }
details summary { cursor: pointer; color: var(--accent); margin: 4px 0; }
.panels { display: grid; grid-template-columns: repeat(auto-fill, minmax(290px, 1fr)); gap: 10px; }
.phase-panel { border: 1px solid #e2e2dc; border-radius: 5px; padding: 6px 6px 4px; background: #fff; }
.phase-panel .ph { font-weight: 600; font-size: 13px; }
.phase-panel .sub { color: var(--muted); font-size: 12px; min-height: 2.9em; }
.phase-panel svg { display: block; width: 100%; height: auto; }
.plots { display: grid; grid-template-columns: repeat(auto-fill, minmax(600px, 1fr)); gap: 12px; }
.plot svg { display: block; width: 100%; height: auto; }
.plot { cursor: crosshair; }
.controls { display: flex; gap: 14px; align-items: center; flex-wrap: wrap; margin: 6px 0 10px; }
.controls label { font-size: 13px; color: #333; }
select, button { font: inherit; font-size: 13px; }
button { padding: 3px 12px; border: 1px solid #aaa; border-radius: 4px; background: #f4f4f0; cursor: pointer; }
input[type=range] { width: 100%; }
.anim-wrap { display: grid; grid-template-columns: minmax(420px, 760px) minmax(260px, 1fr); gap: 16px; align-items: start; }
.anim-info { font-size: 13px; }
.anim-info .big { font-size: 20px; font-weight: 600; font-variant-numeric: tabular-nums; }
.legend-row { display: flex; gap: 12px; flex-wrap: wrap; font-size: 12px; color: #333; margin: 4px 0; }
.swatch { display: inline-block; width: 14px; height: 10px; border-radius: 2px; vertical-align: middle; margin-right: 4px; }
.tactile-row { display: flex; gap: 8px; flex-wrap: wrap; align-items: flex-end; margin: 4px 0 12px; }
.tactile-row figure { margin: 0; text-align: center; font-size: 11px; color: var(--muted); }
.tactile-big { display: flex; gap: 24px; flex-wrap: wrap; align-items: flex-start; }
.scroll { max-height: 420px; overflow: auto; border: 1px solid #eee; }
.sortable th { cursor: pointer; user-select: none; }
.sortable th.sorted-asc::after { content: " \25B2"; font-size: 10px; }
.sortable th.sorted-desc::after { content: " \25BC"; font-size: 10px; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
ul.axes { margin: 6px 0 0; padding-left: 20px; font-size: 13px; }
footer { color: #888; font-size: 12px; padding: 0 32px 24px; }
#selftest { font-family: monospace; }
svg text { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; }
)CSS";

const std::string kRunScript = std::string(
#include "common.js.inc"
) + std::string(
#include "run.js.inc"
);

const std::string kSweepScript = std::string(
#include "common.js.inc"
) + std::string(
#include "sweep.js.inc"
);

}  // namespace

const std::string& run_report_script() { return kRunScript; }
const std::string& sweep_report_script() { return kSweepScript; }

std::string html_page(const std::string& title, const std::string& body_html, const std::string& data_json,
                      const std::string& script) {
  // the script is ours: it must not be able to close its own element
  if (script.find("</script") != std::string::npos || script.find("</SCRIPT") != std::string::npos) {
    std::fprintf(stderr, "haptex report: internal error: page script contains </script\n");
    std::abort();
  }
  std::string page;
  page.reserve(body_html.size() + data_json.size() + script.size() + sizeof(kCss) + 512);
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  // nothing may leave the file: no network, not even a favicon request
  page += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
          "script-src 'unsafe-inline'; img-src data:\">\n";
  page += "<link rel=\"icon\" href=\"data:,\">\n";
  page += "<title>" + html_escape(title) + "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
  page += body_html;
  page += "<script type=\"application/json\" id=\"haptex-data\">" + json_for_script(data_json) + "</script>\n";
  page += "<script>\n\"use strict\";\n(function () {\n" + script + "\n})();\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace haptex::report

// `telenano export SESSION --csv|--hdf5 [--out FILE] [--json]`: converts a
// recorded session (docs/recording.md) to CSV or HDF5.
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "telenano/core/error.hpp"
#include "telenano/runtime/recorder_export.hpp"
#include "telenano/runtime/recorder_reader.hpp"

namespace telenano::app {
namespace {

struct ExportOptions {
  std::string session;
  bool csv = false;
  bool hdf5 = false;
  std::string out;
  bool json = false;
};

void run_export(const ExportOptions& o) {
  if (o.csv == o.hdf5) throw InvalidParameter("--csv/--hdf5", o.csv ? "both" : "neither", "give exactly one of them");
  const runtime::Recording rec = runtime::read_recording(o.session);
  std::filesystem::path out = o.out;
  if (out.empty()) {
    out = o.session;
    out.replace_extension(o.csv ? ".csv" : ".h5");
  }
  if (std::filesystem::path(o.session) == out)
    throw InvalidParameter("--out", out.string(), "would overwrite the session file");
  std::filesystem::path events;
  if (o.csv) {
    events = runtime::export_csv(rec, out);
  } else {
    runtime::export_hdf5(rec, out);
  }
  if (o.json) {
    nlohmann::json doc{{"session", o.session},          {"format", o.csv ? "csv" : "hdf5"},
                       {"out", out.string()},           {"samples", rec.samples.size()},
                       {"events", rec.events.size()},   {"object_records", rec.objects.size()},
                       {"blocks", rec.blocks},          {"tail_bytes_dropped", rec.tail_bytes_dropped},
                       {"tail_reason", rec.tail_reason}};
    if (!events.empty()) doc["events_out"] = events.string();
    if (!events.empty() && !rec.objects.empty()) doc["objects_out"] = runtime::objects_csv_path(out).string();
    print_json(doc);
  } else {
    std::cout << "wrote " << out.string() << ": " << rec.samples.size() << " samples, " << rec.events.size()
              << " events";
    if (!events.empty()) std::cout << " (events in " << events.string() << ")";
    if (!rec.objects.empty())
      std::cout << ", " << rec.objects.size() << " object states"
                << (o.csv ? " (in " + runtime::objects_csv_path(out).string() + ")" : std::string());
    std::cout << '\n';
    if (rec.tail_bytes_dropped > 0)
      std::cout << "note: dropped a torn tail of " << rec.tail_bytes_dropped << " bytes (" << rec.tail_reason << ")\n";
  }
}

const RegisterCommand kExport("export", [](CLI::App& parent) {
  auto opts = std::make_shared<ExportOptions>();
  auto* cmd = parent.add_subcommand("export", "Convert a recorded session to CSV or HDF5");
  cmd->add_option("session", opts->session, "Session file written by the recorder")->required();
  auto* csv = cmd->add_flag("--csv", opts->csv,
                            "Write CSV (samples; events in <out>.events.csv, objects in <out>.objects.csv)");
  auto* hdf5 = cmd->add_flag("--hdf5", opts->hdf5, "Write HDF5 (/samples, /events, /objects)");
  csv->excludes(hdf5);
  cmd->add_option("--out", opts->out, "Output file (default: SESSION with .csv or .h5)");
  cmd->add_flag("--json", opts->json, "Print a JSON summary");
  cmd->callback([opts] { run_export(*opts); });
});

}  // namespace
}  // namespace telenano::app

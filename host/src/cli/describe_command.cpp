// `crackfx describe`: the plug-ins found, or one plug-in's contexts, clips and parameters, as
// text or JSON.
#include <sys/stat.h>

#include <cfloat>
#include <climits>
#include <cstdio>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/console.h"
#include "job/json.h"
#include "job/param_text.h"
#include "job/session.h"
#include "ofx/effect.h"

namespace crackfx::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"plugin", true, true},
    {"json", false, false},
    {"quiet", false, false},
    {"help", false, false},
};

void help() {
  std::fputs(
      "usage: crackfx describe [PLUGIN-ID | BUNDLE-OR-FOLDER] [--plugin PATH] [--json]\n"
      "\n"
      "Without an argument: every OFX image effect found on --plugin, OFX_PLUGIN_PATH,\n"
      "/usr/OFX/Plugins and next to crackfx, in that order; an effect found in several bundles\n"
      "is listed once, from the first (the one that renders), and the others are named. With a\n"
      "plug-in identifier or a bundle path: its contexts, clips and parameters (type, label,\n"
      "default, range, hint, options).\n",
      stdout);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A bundle or folder rather than an identifier (reverse DNS, no slash): searched as --plugin
// PATH is, so a path that is wrong fails as it would there.
bool isPluginPath(const std::string& target) {
  struct stat st;
  return target.find('/') != std::string::npos || endsWith(target, ".ofx.bundle") ||
         ::stat(target.c_str(), &st) == 0;
}

struct ParamInfo {
  std::string name, type, label, hint, parent, defaultText, minText, maxText;
  std::vector<std::string> options;
  bool secret = false, animates = false;
  bool normalised =
      false;  // default given as a fraction of the project (kOfxParamCoordinatesNormalised)
};

std::string numberList(const host::Param& param, const char* prop) {
  const host::PropertySet& p = param.props();
  std::string out;
  bool integer = param.info().kind == host::ValueKind::Int;
  int n = p.count(prop);
  bool unbounded = true;
  for (int i = 0; i < n; ++i) {
    double v = integer ? double(p.intAt(prop, i)) : p.doubleAt(prop, i);
    bool infinite = integer ? (v <= INT_MIN || v >= INT_MAX) : (v <= -DBL_MAX || v >= DBL_MAX);
    unbounded = unbounded && infinite;
    out += (i ? "," : "") + (integer ? std::to_string(long(v)) : job::jsonNumber(v));
  }
  return unbounded ? "" : out;
}

ParamInfo infoOf(const host::Param& param) {
  ParamInfo info;
  const host::PropertySet& p = param.props();
  info.name = param.name();
  info.type = job::paramTypeLabel(param.type());
  info.label = p.stringAt(kOfxPropLabel);
  info.hint = p.stringAt(kOfxParamPropHint);
  info.parent = p.stringAt(kOfxParamPropParent);
  info.secret = p.intAt(kOfxParamPropSecret) != 0;
  info.animates = p.intAt(kOfxParamPropAnimates) != 0;
  if (param.info().kind != host::ValueKind::None) {
    info.defaultText = job::formatParamValue(param, param.defaultValue());
  }
  if (param.type() != kOfxParamTypeBoolean && param.type() != kOfxParamTypeChoice &&
      (param.info().kind == host::ValueKind::Int || param.info().kind == host::ValueKind::Double)) {
    info.minText = numberList(param, kOfxParamPropMin);
    info.maxText = numberList(param, kOfxParamPropMax);
  }
  info.options = p.strings(kOfxParamPropChoiceOption);
  info.normalised =
      p.stringAt(kOfxParamPropDefaultCoordinateSystem) == kOfxParamCoordinatesNormalised;
  return info;
}

void printText(host::Plugin& plugin, std::ostream& out) {
  const host::PropertySet& d = plugin.descriptor()->props();
  out << plugin.id() << "  " << plugin.version() << "  \"" << plugin.label() << "\"\n";
  std::string description = d.stringAt(kOfxPropPluginDescription);
  if (!description.empty()) out << "  " << description << "\n";
  std::string grouping = d.stringAt(kOfxImageEffectPluginPropGrouping);
  if (!grouping.empty()) out << "  group: " << grouping << "\n";
  out << "  bundle: " << plugin.bundlePath() << "\n";
  for (const auto& context : plugin.contexts()) {
    host::Effect* effect = nullptr;
    Status status = plugin.describeInContext(context, &effect);
    out << "  context " << host::contextLabel(context) << "\n";
    if (!status.ok()) {
      out << "    (fails to describe itself: " << status.message() << ")\n";
      continue;
    }
    for (const auto& clip : effect->clips()) {
      out << "    clip " << clip->name() << (clip->isOutput() ? " (output)" : "")
          << (clip->optional() ? " (optional)" : "") << (clip->isMask() ? " (mask)" : "");
      std::string components;
      for (const auto& c : clip->supportedComponents()) {
        components +=
            (components.empty() ? "" : ",") + c.substr(std::string("OfxImageComponent").size());
      }
      if (!components.empty()) out << "  [" << components << "]";
      out << "\n";
    }
    for (const auto& param : effect->params().params()) {
      ParamInfo info = infoOf(*param);
      out << "    param " << info.name << "  " << info.type;
      if (!info.label.empty() && info.label != info.name) out << "  \"" << info.label << "\"";
      if (param->info().kind != host::ValueKind::None) out << "  default " << info.defaultText;
      if (info.normalised) out << " (fraction of the frame)";
      if (!info.minText.empty() || !info.maxText.empty()) {
        out << "  range [" << (info.minText.empty() ? "-inf" : info.minText) << ", "
            << (info.maxText.empty() ? "inf" : info.maxText) << "]";
      }
      if (info.secret) out << "  (secret)";
      out << "\n";
      if (!info.options.empty()) {
        out << "      options:";
        for (std::size_t i = 0; i < info.options.size(); ++i) {
          out << (i ? "," : "") << " " << i << "=" << info.options[i];
        }
        out << "\n";
      }
      if (!info.hint.empty()) out << "      " << info.hint << "\n";
    }
  }
}

std::string jsonList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + job::jsonQuote(items[i]);
  return out + "]";
}

void printJson(host::Plugin& plugin, std::ostream& out, bool summary) {
  using job::jsonQuote;
  const host::PropertySet& d = plugin.descriptor()->props();
  out << "    {\"id\": " << jsonQuote(plugin.id())
      << ", \"version\": " << jsonQuote(plugin.version())
      << ", \"label\": " << jsonQuote(plugin.label())
      << ", \"description\": " << jsonQuote(d.stringAt(kOfxPropPluginDescription))
      << ", \"grouping\": " << jsonQuote(d.stringAt(kOfxImageEffectPluginPropGrouping))
      << ", \"bundle\": " << jsonQuote(plugin.bundlePath()) << ", \"supportsTiles\": "
      << (d.intAt(kOfxImageEffectPropSupportsTiles, 0, 1) ? "true" : "false")
      << ",\n     \"contexts\": [";
  bool firstContext = true;
  for (const auto& context : plugin.contexts()) {
    out << (firstContext ? "\n" : ",\n")
        << "      {\"name\": " << jsonQuote(host::contextLabel(context));
    firstContext = false;
    host::Effect* effect = nullptr;
    if (summary || !plugin.describeInContext(context, &effect).ok()) {
      out << "}";
      continue;
    }
    out << ", \"clips\": [";
    for (std::size_t i = 0; i < effect->clips().size(); ++i) {
      const auto& clip = effect->clips()[i];
      out << (i ? ", " : "") << "{\"name\": " << jsonQuote(clip->name())
          << ", \"output\": " << (clip->isOutput() ? "true" : "false")
          << ", \"optional\": " << (clip->optional() ? "true" : "false")
          << ", \"mask\": " << (clip->isMask() ? "true" : "false")
          << ", \"components\": " << jsonList(clip->supportedComponents()) << "}";
    }
    out << "],\n       \"params\": [";
    const auto& params = effect->params().params();
    for (std::size_t i = 0; i < params.size(); ++i) {
      ParamInfo info = infoOf(*params[i]);
      out << (i ? ",\n         " : "\n         ") << "{\"name\": " << jsonQuote(info.name)
          << ", \"type\": " << jsonQuote(info.type)
          << ", \"ofxType\": " << jsonQuote(params[i]->type())
          << ", \"label\": " << jsonQuote(info.label)
          << ", \"default\": " << jsonQuote(info.defaultText);
      if (!info.minText.empty()) out << ", \"min\": " << jsonQuote(info.minText);
      if (!info.maxText.empty()) out << ", \"max\": " << jsonQuote(info.maxText);
      if (!info.options.empty()) out << ", \"options\": " << jsonList(info.options);
      if (info.normalised) out << ", \"defaultIsFractionOfFrame\": true";
      out << ", \"hint\": " << jsonQuote(info.hint) << ", \"parent\": " << jsonQuote(info.parent)
          << ", \"secret\": " << (info.secret ? "true" : "false")
          << ", \"animates\": " << (info.animates ? "true" : "false") << "}";
    }
    out << "]}";
  }
  out << "]}";
}

int runDescribeCommand(int argc, char** argv) {
  Args args;
  Status status = parseArgs(argc, argv, 1, kOptions, &args);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  if (args.has("help")) {
    help();
    return 0;
  }
  if (args.positional.size() > 1) {
    std::fprintf(stderr, "crackfx: error: describe takes one plug-in identifier or path\n");
    return 2;
  }
  Console console(args.has("quiet"), false);
  job::SessionOptions options;
  options.pluginPaths = args.values("plugin");
  std::string target = args.positional.empty() ? "" : args.positional[0];
  bool byPath = !target.empty() && isPluginPath(target);
  if (byPath) options.pluginPaths.insert(options.pluginPaths.begin(), target);
  options.standardPaths = !byPath;
  options.exeDir = executableDir();
  options.ui = &console;
  std::unique_ptr<job::Session> session;
  status = job::Session::open(options, &session);
  if (!status.ok()) {
    console.error(status.message());
    return 1;
  }

  std::vector<host::Plugin*> plugins;
  if (byPath) {
    plugins = session->explicitPlugins();
  } else if (!target.empty()) {
    host::Plugin* plugin = nullptr;
    status = session->findPlugin(target, &plugin);
    if (!status.ok()) {
      console.error(status.message());
      return 1;
    }
    plugins.push_back(plugin);
  } else {
    for (const auto& plugin : session->library().plugins()) plugins.push_back(plugin.get());
  }
  bool summary = target.empty();
  bool json = args.has("json");
  std::ostringstream out;
  if (json) out << "{\"plugins\": [\n";
  int shown = 0;
  int failures = 0;
  for (host::Plugin* plugin : plugins) {
    status = plugin->describe();
    if (!status.ok()) {
      console.error(status.message());
      ++failures;
      continue;
    }
    if (json) {
      if (shown) out << ",\n";
      printJson(*plugin, out, summary);
    } else if (summary) {
      std::string contexts;
      for (const auto& c : plugin->contexts())
        contexts += (contexts.empty() ? "" : ",") + host::contextLabel(c);
      out << plugin->id() << "  " << plugin->version() << "  \"" << plugin->label() << "\"  ["
          << contexts << "]  " << plugin->bundlePath() << "\n";
    } else {
      if (shown) out << "\n";
      printText(*plugin, out);
    }
    ++shown;
  }
  if (json) out << "\n]}\n";
  for (const auto& problem : session->library().problems()) console.warning(problem);
  for (const auto& copy : session->library().ignoredCopies()) console.info(copy);
  std::fputs(out.str().c_str(), stdout);
  if (!json && shown == 0 && failures == 0) console.info("no OFX image effect plug-ins found");
  return failures > 0 ? 1 : 0;
}

}  // namespace

Command describeCommand() {
  return {"describe", "  crackfx describe [PLUGIN-ID | BUNDLE-OR-FOLDER] [--json]",
          runDescribeCommand};
}

}  // namespace crackfx::cli

#include "job/passes.h"

#include <algorithm>
#include <cctype>

#include "job/param_text.h"

namespace crackfx::job {
namespace {

// The standard channels of the passes compositors know by name (the CrackFX "output" options).
struct KnownPass {
  const char* label;  // lower case
  std::vector<PassChannel> channels;
};

const std::vector<KnownPass>& knownPasses() {
  static const std::vector<KnownPass> known = {
      {"beauty", {{"R", 0, false}, {"G", 1, false}, {"B", 2, false}, {"A", 3, false}}},
      {"fragments",
       {{"fragments.R", 0, false},
        {"fragments.G", 1, false},
        {"fragments.B", 2, false},
        {"fragments.A", 3, false}}},
      {"shadow", {{"shadow.Y", 0, false}}},
      {"crack matte", {{"crack.A", 3, false}}},
      {"fragment id",
       {{"id.R", 0, false}, {"id.G", 1, false}, {"id.B", 2, false}, {"id.A", 3, false}}},
      // Depth in metres, piece ids and motion in pixels need more than half's 11 bits.
      {"depth", {{"Z", 0, true}, {"piece.id", 1, true}}},
      {"motion", {{"motion.X", 0, true}, {"motion.Y", 1, true}}},
  };
  return known;
}

const KnownPass* findKnown(const std::string& label) {
  std::string key = lower(label);
  for (const auto& known : knownPasses()) {
    if (key == known.label) return &known;
  }
  return nullptr;
}

// A label as a channel-name prefix: lower case, no white space, no '.' (the pass separator).
std::string prefixOf(const std::string& label, int option) {
  std::string prefix;
  for (char c : lower(label)) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    prefix += c == '.' ? '_' : c;
  }
  return prefix.empty() ? "option" + std::to_string(option) : prefix;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return parts;
}

std::string choiceNames(const host::ParamSet& params) {
  std::string names;
  for (const auto& p : params.params()) {
    if (p->type() == kOfxParamTypeChoice) names += (names.empty() ? "" : ", ") + p->name();
  }
  return names.empty() ? std::string("it has none") : names;
}

}  // namespace

Status parsePassRequest(const std::string& text, PassRequest* request) {
  *request = PassRequest();
  request->text = text;
  std::string t = trim(text);
  if (t.empty()) return Status::success();
  auto equals = t.find('=');
  request->param = trim(t.substr(0, equals));
  if (request->param.empty()) {
    return Status::error("--passes '" + text +
                         "' names no parameter; write --passes PARAM or --passes "
                         "PARAM=OPTION,OPTION (e.g. --passes output=Beauty,Shadow)");
  }
  if (equals == std::string::npos) return Status::success();
  for (const auto& part : split(t.substr(equals + 1))) {
    std::string option = trim(part);
    if (option.empty()) {
      return Status::error("--passes '" + text +
                           "' has an empty option; list options separated by commas, e.g. "
                           "--passes " +
                           request->param + "=Beauty,Shadow");
    }
    request->options.push_back(option);
  }
  return Status::success();
}

std::vector<PassChannel> passChannels(const std::string& label, int option, bool rgba) {
  if (rgba) return findKnown("beauty")->channels;
  if (const KnownPass* known = findKnown(label)) return known->channels;
  std::string prefix = prefixOf(label, option);
  return {{prefix + ".R", 0, false},
          {prefix + ".G", 1, false},
          {prefix + ".B", 2, false},
          {prefix + ".A", 3, false}};
}

Status planPasses(const host::ParamSet& params, const std::string& pluginId,
                  const PassRequest& request, PassPlan* plan) {
  *plan = PassPlan();
  plan->param = request.param;
  std::string where = request.text.empty() ? "--passes" : "--passes " + request.text;
  const host::Param* param = params.find(request.param);
  if (!param) {
    std::vector<std::string> names;
    for (const auto& p : params.params()) {
      if (p->type() == kOfxParamTypeChoice) names.push_back(p->name());
    }
    std::string close = closestName(request.param, names);
    return Status::error(where + ": plug-in " + pluginId + " has no parameter '" + request.param +
                         "'" + (close.empty() ? "" : "; did you mean '" + close + "'?") +
                         " (--passes takes a choice parameter: " + choiceNames(params) + ")");
  }
  if (param->type() != kOfxParamTypeChoice) {
    return Status::error(where + ": parameter " + param->name() + " of " + pluginId + " is " +
                         aParamType(param->type()) + ", not a choice; name a choice parameter (" +
                         choiceNames(params) + ")");
  }
  std::vector<std::string> labels = param->props().strings(kOfxParamPropChoiceOption);
  if (labels.empty()) {
    return Status::error(where + ": parameter " + param->name() + " of " + pluginId +
                         " has no options to render");
  }
  std::vector<int> chosen;
  if (request.options.empty()) {
    for (std::size_t i = 0; i < labels.size(); ++i) chosen.push_back(int(i));
  }
  for (const auto& text : request.options) {
    host::ParamValue value;
    Status status = parseParamValue(*param, text, &value);
    if (!status.ok()) return Status::error(where + ": " + status.message());
    int option = int(value.numbers.at(0));
    if (std::find(chosen.begin(), chosen.end(), option) != chosen.end()) {
      return Status::error(where + ": option '" + labels[std::size_t(option)] +
                           "' is given twice; give each once");
    }
    chosen.push_back(option);
  }
  // Rendered in the choice's own order whatever order they were typed in: a plug-in that
  // shares work between the passes of a frame sees the same sequence every time.
  std::sort(chosen.begin(), chosen.end());

  bool hasBeauty = false;
  for (int option : chosen) hasBeauty = hasBeauty || lower(labels[std::size_t(option)]) == "beauty";
  bool rgbaTaken = hasBeauty;
  for (int option : chosen) {
    Pass pass;
    pass.option = option;
    pass.label = labels[std::size_t(option)];
    bool rgba = false;
    if (!rgbaTaken && !findKnown(pass.label)) rgba = rgbaTaken = true;
    pass.channels = passChannels(pass.label, option, rgba);
    for (const auto& other : plan->passes) {
      for (const auto& a : other.channels) {
        for (const auto& b : pass.channels) {
          if (a.name == b.name) {
            return Status::error(where + ": options '" + other.label + "' and '" + pass.label +
                                 "' of parameter " + param->name() + " would both be channel " +
                                 a.name + "; render them in separate files");
          }
        }
      }
    }
    plan->passes.push_back(std::move(pass));
  }
  return Status::success();
}

std::string describePasses(const PassPlan& plan) {
  std::string text = plan.param + ":";
  for (std::size_t i = 0; i < plan.passes.size(); ++i) {
    const Pass& pass = plan.passes[i];
    text += std::string(i ? "; " : " ") + pass.label + "=";
    for (std::size_t c = 0; c < pass.channels.size(); ++c) {
      text += (c ? "," : "") + pass.channels[c].name;
    }
  }
  return text;
}

}  // namespace crackfx::job

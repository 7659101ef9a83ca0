// --set values and keys as people type them, on parameters of every type a plug-in can define:
// parseSetting and parseParamValue either give a value of the parameter's shape, in its range,
// that formatParamValue writes back as text reading the same value, or a message; the keys made
// from them interpolate to finite values of that shape. Lines of the input are settings.
#include <cfloat>
#include <cmath>
#include <memory>
#include <vector>

#include "fuzz_check.h"
#include "job/param_text.h"
#include "ofx/param.h"

namespace {

using crackfx::host::Param;
using crackfx::host::ParamValue;
using crackfx::host::ValueKind;

std::unique_ptr<Param> makeParam(const char* type, const char* name) {
  auto param = std::make_unique<Param>(type, name);
  auto& props = param->props();
  const crackfx::host::ParamTypeInfo info = param->info();
  if (info.kind == ValueKind::Int) {
    props.setInts(kOfxParamPropMin, std::vector<int>(std::size_t(info.components), -50));
    props.setInts(kOfxParamPropMax, std::vector<int>(std::size_t(info.components), 5000));
  } else if (info.kind == ValueKind::Double && std::string(type) != kOfxParamTypeDouble2D) {
    props.setDoubles(kOfxParamPropMin, std::vector<double>(std::size_t(info.components), -1e6));
    props.setDoubles(kOfxParamPropMax, std::vector<double>(std::size_t(info.components), 1e6));
  }  // 2D doubles keep the host's default range: unbounded
  if (std::string(type) == kOfxParamTypeChoice) {
    const char* options[] = {"Even", "Central", "even ", "Délai", ""};
    for (int i = 0; i < 5; ++i) props.setString(kOfxParamPropChoiceOption, i, options[i]);
  }
  return std::make_unique<Param>(*param, true);
}

std::vector<std::unique_ptr<Param>>& params() {
  static std::vector<std::unique_ptr<Param>> all = [] {
    std::vector<std::unique_ptr<Param>> v;
    const char* types[] = {kOfxParamTypeInteger,   kOfxParamTypeDouble,    kOfxParamTypeBoolean,
                           kOfxParamTypeChoice,    kOfxParamTypeRGBA,      kOfxParamTypeRGB,
                           kOfxParamTypeDouble2D,  kOfxParamTypeInteger2D, kOfxParamTypeDouble3D,
                           kOfxParamTypeInteger3D, kOfxParamTypeString,    kOfxParamTypeCustom,
                           kOfxParamTypeGroup,     kOfxParamTypePushButton};
    for (const char* type : types) v.push_back(makeParam(type, type));
    return v;
  }();
  return all;
}

void checkShape(const Param& param, const ParamValue& value, const std::string& what) {
  const crackfx::host::ParamTypeInfo info = param.info();
  if (info.kind == ValueKind::Text) return;
  FUZZ_CHECK(int(value.numbers.size()) == info.components, what);
  for (double v : value.numbers) {
    FUZZ_CHECK(std::isfinite(v), what);
    if (info.kind == ValueKind::Int) FUZZ_CHECK(v == std::floor(v), what);
  }
}

void checkValue(const Param& param, const ParamValue& value, const std::string& text) {
  checkShape(param, value, "parsed '" + text + "'");
  const std::string written = crackfx::job::formatParamValue(param, value);
  ParamValue again;
  const crackfx::Status reread = crackfx::job::parseParamValue(param, written, &again);
  FUZZ_CHECK(reread.ok(), "'" + text + "' written as '" + written + "': " + reread.message());
  FUZZ_CHECK(again == value, "'" + text + "' written as '" + written + "' reads differently");
}

void apply(Param& param, const crackfx::job::ParamSetting& setting, const ParamValue& value) {
  if (setting.keyed) {
    param.setKey(setting.frame, value);
    param.keysChanged();
  } else {
    param.curve().clear();
    param.keysChanged();
    param.setStaticValue(value);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;
  crackfx::fuzz::Input in(data, size);
  auto& all = params();
  for (auto& p : all) {
    p->curve().clear();
    p->keysChanged();
  }
  std::vector<double> times = {0.0, 1.0};
  while (in.left() > 0) {
    Param& param = *all[in.byte() % all.size()];
    const std::string arg = in.text(512);
    crackfx::job::ParamSetting setting;
    const crackfx::Status parsed = crackfx::job::parseSetting(arg, &setting);
    if (!parsed.ok()) {
      FUZZ_CHECK(!parsed.message().empty(), arg);
      continue;
    }
    FUZZ_CHECK(!setting.name.empty(), arg);
    FUZZ_CHECK(!setting.keyed || std::isfinite(setting.frame), arg);
    ParamValue value;
    const crackfx::Status status = crackfx::job::parseParamValue(param, setting.text, &value);
    if (!status.ok()) {
      FUZZ_CHECK(!status.message().empty(), arg);
      continue;
    }
    checkValue(param, value, setting.text);
    apply(param, setting, value);
    if (setting.keyed) times.push_back(setting.frame + 0.5);
  }
  for (auto& p : all) {
    if (p->info().kind == ValueKind::None) continue;
    for (double t : times) checkShape(*p, p->valueAt(t), "value at " + std::to_string(t));
  }
  return 0;
}

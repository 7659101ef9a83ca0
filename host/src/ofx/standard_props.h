// The properties the OFX specification gives each kind of object, with their types,
// dimensions and defaults. A plug-in may set only what is defined here; anything else answers
// kOfxStatErrUnknown, as the specification says.
#pragma once

#include <string>

#include "ofx/property_set.h"

namespace crackfx::host {

// What this host is and can do (kOfxPropName, capabilities): the host property set.
void defineHostProps(PropertySet& props);

// An effect descriptor (kOfxActionDescribe and kOfxImageEffectActionDescribeInContext).
void defineEffectDescriptorProps(PropertySet& props, const std::string& bundleFolder);
// What an instance adds to its descriptor's properties; the values are set at creation.
void defineEffectInstanceProps(PropertySet& props);

void defineClipDescriptorProps(PropertySet& props, const std::string& name);
void defineClipInstanceProps(PropertySet& props);

// Every property of a parameter of `type` (kOfxParamType*), with the specification's defaults.
void defineParamDescriptorProps(PropertySet& props, const std::string& type,
                                const std::string& name);

}  // namespace crackfx::host

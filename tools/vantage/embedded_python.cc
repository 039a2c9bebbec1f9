// The module an embedded interpreter of the `vantage` program imports for the state's types
// (python/bridge/policy_bridge.h); the Python package registers the same types in its own.

#include <pybind11/embed.h>

#include "python/bridge/policy_bridge.h"

PYBIND11_EMBEDDED_MODULE(_vantage_policy, m) { vantage::python::RegisterPolicyTypes(m); }

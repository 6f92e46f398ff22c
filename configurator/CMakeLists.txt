# The configurator process and its transport-free core arrive with the DDS runtime (docs/architecture.md).

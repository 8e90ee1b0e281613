# Cross-process tests over real DDS. Unit tests live beside each library.
add_subdirectory(contract)
add_subdirectory(integration)

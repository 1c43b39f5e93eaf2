"""Python helpers shared by the project's scripts in tools/."""

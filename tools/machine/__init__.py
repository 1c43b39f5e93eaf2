"""What the machine itself does during a measurement (tools/soak, tools/exec-profile)."""

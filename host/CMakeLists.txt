# The crackfx CLI host.

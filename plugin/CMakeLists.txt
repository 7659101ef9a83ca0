# The OFX plugin bundle CrackFX.ofx.bundle.

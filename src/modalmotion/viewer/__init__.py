"""The browser viewer: scene files (JSON header + binary buffers), HTML, server."""

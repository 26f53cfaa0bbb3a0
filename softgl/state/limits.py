"""The implementation limits softgl reports through glGet (and enforces)."""
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6
MAX_VIEWPORT_DIM = 16384          # GL_MAX_VIEWPORT_DIMS, as Mesa reports
MAX_ATTRIB_STACK_DEPTH = 16
MAX_LIST_NESTING = 64

"""GL state of one context (being written)."""


class GLState:
    def __init__(self, ctx):
        self.ctx = ctx

    def flush(self):
        pass

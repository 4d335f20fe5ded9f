"""diagbt: teach a robot by talking to it (DiaGBT, dialogue-generated behavior trees)."""

__version__ = "0.1.0"

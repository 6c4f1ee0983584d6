import os

os.environ.setdefault("CI", "1")
import torch

torch.set_num_threads(1)  # targets are per core

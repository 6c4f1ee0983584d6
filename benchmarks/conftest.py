import os

os.environ.setdefault("CI", "1")
import torch  # noqa: E402

torch.set_num_threads(1)  # targets are per core

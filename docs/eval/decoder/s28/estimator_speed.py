"""Session 28: the estimator (c2f_evaluate) with the crop decoder's blocks computed as before (upsample + 3x3
conv) or after (the equal transposed convolution, CropDecoder._up_conv), one process each:
python estimator_speed.py before|after OUT [c2f_evaluate options]"""

import sys

from c2f_pose_ros.models import decoder as dec
from c2f_pose_ros.tools import evaluate

if sys.argv[1] == "before":
    sys.path.insert(0, __file__.rsplit("/", 1)[0])
    from up_conv import old_forward  # noqa: E402

    dec.CropDecoder.forward = old_forward
elif sys.argv[1] != "after":
    raise SystemExit("first argument: before or after")
sys.exit(evaluate.main(["--out", sys.argv[2], *sys.argv[3:]]))

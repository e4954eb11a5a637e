"""``--write-urdf``: the copy of the URDF, read back, has the identified link parameters."""

import numpy as np
import pytest

from derive.arm import load_description
from identify import IdentifyError
from identify.urdf import write_urdf

from .plant import package


def test_written_urdf_reads_back_as_the_identified_parameters(generated_package, tmp_path):
    pkg = package(generated_package, "arm6")
    theta = np.array(pkg.THETA)
    theta[:60] *= np.linspace(0.8, 1.2, 60)       # other numbers per link
    theta[:60:10] = np.asarray(pkg.THETA)[:60:10] * 1.3
    name = write_urdf(tmp_path, pkg, theta)
    desc = load_description(str(tmp_path / name))
    assert [j.name for j in desc.joints] == list(pkg.JOINT_NAMES)
    np.testing.assert_allclose(desc.standard_params()[:60], theta[:60], rtol=1e-12,
                               atol=1e-15)
    # the camera merged into link 3 lost its own inertial
    assert "camera_link" in (tmp_path / name).read_text()
    assert (tmp_path / name).read_text().count("<inertial>") == 7   # base_link + 6 links


def test_a_dh_robot_has_no_urdf(generated_package, tmp_path):
    with pytest.raises(IdentifyError, match="needs a robot described by a URDF"):
        write_urdf(tmp_path, package(generated_package, "planar3"), np.zeros(30))

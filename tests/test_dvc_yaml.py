"""dvc.yaml generation: output paths with wildcards become the folders that hold them."""

from speechmorph.workflow_tools.dvc_yaml import _out_root


def test_out_root_is_the_folder_of_the_first_wildcard():
    assert _out_root("results/c/stabilize/motion/{uid}") == "results/c/stabilize/motion"
    assert _out_root("results/c/trajectory/sweep/lambda_{lam}_order_{order}.json") == "results/c/trajectory/sweep"
    assert _out_root("results/c/render/heldout/{uid}.mp4") == "results/c/render/heldout"
    assert _out_root("results/c/metrics/mmm.json") == "results/c/metrics/mmm.json"

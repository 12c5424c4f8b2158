"""Parameter validation: params.yaml is valid, holds the thesis' defaults, and bad values name their key."""

import copy

import pytest
import yaml

from speechmorph import config
from speechmorph.errors import ParamsError

from conftest import REPO


@pytest.fixture
def params():
    return yaml.safe_load((REPO / "params.yaml").read_text())


def test_params_yaml_is_valid_and_has_the_thesis_defaults(params):
    cfg = config.validate(params, REPO)
    assert cfg["pca"]["components"] == 15 and cfg["pca"]["em_iterations"] == 10
    assert cfg["prototypes"]["count"] == 46 and cfg["flows"]["neighbours"] == 20
    assert cfg["trajectory"]["lambda"] is None and cfg["trajectory"]["order"] is None   # the sweep's optimum
    assert 1000 in cfg["trajectory"]["sweep"]["lambdas"] and 4 in cfg["trajectory"]["sweep"]["orders"]
    assert cfg["trajectory"]["learning_rate"] == 1e-5 and cfg["trajectory"]["iterations"] == 10
    assert cfg["synthesis"]["top_k_beta"] == 10 and cfg["render"]["noise_images"] == 200
    assert cfg["corpus"]["kind"] == "synthetic"


def test_defaults_are_filled_in(params):
    del params["pca"]
    del params["corpus"]["synthetic"]["mix"]
    cfg = config.validate(params, REPO)
    assert cfg["pca"] == {"components": 15, "em_iterations": 10, "validation_frames": 1500}
    assert cfg["corpus"]["synthetic"]["mix"]["sentence"] == 0.30


@pytest.mark.parametrize("key, value, message", [
    (("corpus", "synthetic", "n_utterances"), -1, "corpus.synthetic.n_utterances: -1 is less than the minimum of 1"),
    (("corpus", "kind"), "dvd", "corpus.kind: 'dvd' is not one of"),
    (("corpus", "on_error"), "ignore", "corpus.on_error: 'ignore' is not one of"),
    (("pca", "components"), 0, "pca.components: 0 is less than the minimum of 1"),
    (("trajectory", "lambda"), "big", "trajectory.lambda: 'big' is not of type 'number'"),
])
def test_a_wrong_value_names_its_key(params, key, value, message):
    node = params
    for k in key[:-1]:
        node = node[k]
    node[key[-1]] = value
    with pytest.raises(ParamsError) as err:
        config.validate(params, REPO)
    assert message in str(err.value)


def test_an_unknown_key_is_an_error(params):
    params["pca"]["component"] = 15
    with pytest.raises(ParamsError, match=r"params: pca: Additional properties are not allowed \('component' was unexpected\)"):
        config.validate(params, REPO)


def test_a_missing_corpus_path_is_named(params, tmp_path):
    params["corpus"].update(kind="grid", path="no/such/folder")
    with pytest.raises(ParamsError, match="corpus.path: folder no/such/folder does not exist"):
        config.validate(params, tmp_path)
    params["corpus"]["path"] = None
    with pytest.raises(ParamsError, match="corpus.path: required for corpus.kind 'grid'"):
        config.validate(params, tmp_path)


def test_fetch_needs_a_source_and_checksums(params):
    params["corpus"].update(kind="grid", path="data/x", fetch={"enabled": True})
    with pytest.raises(ParamsError) as err:
        config.validate(params, REPO)
    assert "corpus.fetch.source: required" in str(err.value)
    assert "corpus.fetch.checksums: required" in str(err.value)


def test_overlays_merge_nested_keys(tmp_path):
    overlay = tmp_path / "o.yaml"
    overlay.write_text("corpus:\n  synthetic:\n    n_utterances: 3\n")
    cfg = config.load([REPO / "params.yaml", overlay], REPO)
    assert cfg["corpus"]["synthetic"]["n_utterances"] == 3
    assert cfg["corpus"]["synthetic"]["height"] == 240  # untouched sibling kept


def test_a_negative_seed_is_an_error(params):
    bad = copy.deepcopy(params)
    bad["seed"] = -5
    with pytest.raises(ParamsError, match="seed: -5 is less than the minimum of 0"):
        config.validate(bad, REPO)


@pytest.mark.parametrize("overlay, message", [
    ({"mmm": {"holdout_every": 30}}, "mmm.holdout_every: 30 holds out no utterance of the 24; the MMM evaluation, "
                                     "held-out renders, lip sync and Turing export need at least one: set it between 1 and 24"),
    ({"trajectory": {"sweep": {"folds": 30}}}, "trajectory.sweep.folds: 30 folds, but only 22 training utterances; "
                                               "set it at most 22"),
    ({"mmm": {"training_utterances": 23}}, "mmm.training_utterances: 23, but the corpus has only 22 training "
                                           "utterances; set it at most 22"),
    ({"mmm": {"training_utterances": 4}}, "trajectory.sweep.folds: 5 folds, but only 4 training utterances"),
])
def test_corpus_limits_are_checked_up_front(overlay, message):
    import yaml

    from speechmorph.config import check_corpus_limits, validate

    cfg = yaml.safe_load((REPO / "params.yaml").read_text())
    for key, value in overlay.items():
        cfg[key] = {**cfg[key], **value}
    validate(cfg, root=REPO)
    ids = [f"syn{i:04d}" for i in range(24)]
    with pytest.raises(ParamsError, match=message):
        check_corpus_limits(cfg, ids)
    check_corpus_limits(validate(yaml.safe_load((REPO / "params.yaml").read_text()), root=REPO), ids)


def test_nested_command_line_values_are_read_as_their_type():
    # what `snakemake --config pca='{components: 0}'` hands over: the nested value as a string
    cfg = yaml.safe_load((REPO / "params.yaml").read_text())
    cfg["pca"] = {**cfg["pca"], "components": "0"}
    with pytest.raises(ParamsError, match="params: pca.components: 0 is less than the minimum of 1"):
        config.validate(cfg, root=REPO)
    cfg["pca"]["components"] = "12"
    assert config.validate(cfg, root=REPO)["pca"]["components"] == 12
    cfg["corpus"] = {**cfg["corpus"], "name": "123"}                  # a string key stays a string
    assert config.validate(cfg, root=REPO)["corpus"]["name"] == "123"


def test_nested_list_values_are_read_as_their_items_type():
    """`--config 'trajectory={sweep: {orders: [1, 2]}}'` hands the list over as ['1', '2']: at
    8766ae5 refused ("'1' is not of type 'integer'")."""
    cfg = yaml.safe_load((REPO / "params.yaml").read_text())
    cfg["trajectory"] = {**cfg["trajectory"], "sweep": {**cfg["trajectory"]["sweep"], "orders": ["1", "2"],
                                                         "lambdas": ["10", "1e3"]}}
    sweep = config.validate(cfg, root=REPO)["trajectory"]["sweep"]
    assert sweep["orders"] == [1, 2] and sweep["lambdas"] == [10, 1000.0]
    cfg["trajectory"]["sweep"]["orders"] = ["0"]
    with pytest.raises(ParamsError, match=r"params: trajectory.sweep.orders.0: 0 is less than the minimum of 1"):
        config.validate(cfg, root=REPO)

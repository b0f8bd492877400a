"""Store: queries as pandas frames, refusing SQL injection as `jumpsweep query` does."""
import pytest

import jumpsweep as js
from conftest import run_cli, without_wall_times


def test_frames_equal_the_cli_query(tiny_db):
    import json
    store = js.Store(tiny_db)
    df = store.query(sweep="table4", columns=["key", "status", "performance_m", "stiffness"])
    _, out, _ = run_cli("query", "--db", tiny_db, "--sweep", "table4", "--columns",
                        "key,status,performance_m,stiffness", "--format", "json")
    assert df.to_dict("records") == json.loads(out)
    assert len(store.runs()) == 4 and set(store.results()["status"]) <= {"ok", "infeasible"}
    assert store.sweeps() == ["table4"]
    key = df["key"][0]
    assert store.spec(key[:10])["robot"] == "biarticular"
    assert list(store.samples(key).columns) == js.columns()
    assert store.sql("SELECT count(*) AS n FROM runs")["n"][0] == 4


INJECTIONS = [
    ("where", ["status = ok' OR '1'='1"]),
    ("where", ["status = x; DROP TABLE runs"]),
    ("columns", ["key; DROP TABLE runs"]),
    ("columns", ["(SELECT spec_json FROM runs)"]),
    ("order_by", "key; DELETE FROM runs"),
    ("where", ["1=1 --"]),
]


@pytest.mark.parametrize("arg,value", INJECTIONS)
def test_query_refuses_injection_as_the_cli_does(tiny_db, arg, value):
    store = js.Store(tiny_db)
    flag = {"where": "--where", "columns": "--columns", "order_by": "--order-by"}[arg]
    values = value if isinstance(value, list) else [value]
    code, out, err = run_cli("query", "--db", tiny_db, flag, *values, "--format", "json", check=False)
    if code == 2:  # the CLI refuses it: so does Python, with its message
        with pytest.raises(ValueError) as e:
            store.query(**{arg: value})
        assert err.strip().removeprefix("jumpsweep: ") in str(e.value)
    else:  # a value bound as a parameter matches nothing, as on the CLI
        assert code == 0
        import json
        assert store.query(**{arg: value}).to_dict("records") == json.loads(out) == []
    assert len(store.runs()) == 4  # nothing dropped or deleted


def test_sql_is_read_only_and_store_is_read_only_by_default(tiny_db, tmp_path):
    store = js.Store(tiny_db)
    for statement in ("DELETE FROM runs", "DROP TABLE runs", "ATTACH DATABASE 'x.db' AS x",
                      "SELECT 1; DELETE FROM runs"):
        with pytest.raises(ValueError):
            store.sql(statement)
    with pytest.raises(ValueError, match="max_rows"):
        store.sql("SELECT * FROM runs", max_rows=0)
    assert len(store.runs()) == 4
    with pytest.raises(ValueError, match="no database"):
        js.Store(tmp_path / "missing.db")
    assert not (tmp_path / "missing.db").exists()
    not_db = tmp_path / "text.db"
    not_db.write_text("hello")
    with pytest.raises((ValueError, js.DatabaseError)):
        js.Store(not_db).runs()


def test_report_and_validate_are_the_clis(tiny_db):
    table = js.report(tiny_db, "table4")
    _, out, _ = run_cli("report", "table4", "--db", tiny_db)
    assert table == out and "Table IV" in table
    with pytest.raises(ValueError, match="table9"):
        js.report(tiny_db, "table9")
    with pytest.raises(ValueError, match="run_sweep"):
        js.cli("run", "x.json")


def test_validate_is_the_clis(tiny_db):
    key = js.Store(tiny_db).query(where=["status = ok"], columns=["key"])["key"][0]
    text = js.validate(tiny_db, key[:12], "--no-robust", "--json")
    rows = __import__("json").loads(text)
    assert rows and all(r["key"] == key for r in rows)
    _, out, _ = run_cli("validate", key[:12], "--db", tiny_db, "--no-robust", "--json")
    # The same re-simulations, MuJoCo's included.
    assert without_wall_times(__import__("json").loads(out)) == without_wall_times(rows)
    with pytest.raises(ValueError, match="no run"):
        js.validate(tiny_db, "ffffffffffff")

import pytest

from provide.names import check_name, check_scope, scope_of, within


@pytest.mark.parametrize("name", ["/x", "/mission/discovery/goalArea", "/a/b-c/d_1"])
def test_valid_names(name):
    assert check_name(name) == name


@pytest.mark.parametrize("name", ["x", "/", "/a/", "//a", "/a//b", "", 3, None, "/" + "a" * 300])
def test_invalid_names_say_why(name):
    with pytest.raises(ValueError, match="name"):
        check_name(name)


def test_scope_of_and_within():
    assert scope_of("/mission/discovery/goalArea") == "/mission/discovery"
    assert scope_of("/x") == "/"
    assert within("/mission/discovery", "/mission")
    assert within("/mission", "/mission")
    assert within("/anything", "/")
    assert not within("/missionary", "/mission")
    assert not within("/mission", "/mission/discovery")
    assert check_scope("/") == "/"

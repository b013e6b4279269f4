#!/usr/bin/python3
"""rostest: the browser sketch page driven in headless Chromium like a user does.

Draws the paper's Fig. 2 route with mouse events on the page's canvas (the elements of
tests/data/sketches/fig2_townhall_to_railway.json, one landmark, line, junction and dashed line
at a time), checks the live RIL and script, sends the route and compares /ril/symbolic_route
with Fig. 4. Screenshots are kept under ~artifact_dir.
"""
import json
import os
import shutil
import sys
import tempfile
import threading
import time
import unittest
import urllib.error
import urllib.request

import rospy
import rostest
from ril_msgs.msg import SymbolicRoute
from selenium import webdriver
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.actions.action_builder import ActionBuilder
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from topic_store import keep  # noqa: E402

WAIT = 30.0  # s, wall time for the page, a reading or a published route
ORIGIN = (480, 600)  # the robot's image on the page's canvas (sketch.js)
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--no-first-run", "--disable-sync",
                  "--disable-extensions", "--disable-dev-shm-usage", "--window-size=1500,1000"]


class SketchPageTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sketch_page_test")
        golden = rospy.get_param("~golden_dir")
        sketches = rospy.get_param("~sketch_dir")
        cls.artifacts = rospy.get_param("~artifact_dir", "") or os.path.join(
            tempfile.gettempdir(), "ril_sketch_page")
        os.makedirs(cls.artifacts, exist_ok=True)
        with open(os.path.join(golden, "fig4_townhall_to_railway.sym")) as f:
            cls.fig4 = f.read()
        with open(os.path.join(golden, "fig2_townhall_to_railway.ril")) as f:
            cls.fig2_ril = f.read()
        with open(os.path.join(sketches, "fig2_townhall_to_railway.json")) as f:
            cls.fig2 = json.load(f)
        cls.cond = threading.Condition()
        cls.routes = []
        rospy.Subscriber("/ril/symbolic_route", SymbolicRoute, keep(cls, "routes", append=True))
        deadline = time.time() + WAIT
        while not rospy.has_param("/sketch_server/url") and time.time() < deadline:
            time.sleep(0.1)
        cls.url = rospy.get_param("/sketch_server/url")
        assert cls.url.startswith("http://127.0.0.1:"), "sketch_server must listen on loopback: " + cls.url
        cls.profile = tempfile.mkdtemp(prefix="ril_sketch_chromium_")
        options = webdriver.ChromeOptions()
        options.binary_location = "/usr/bin/chromium"
        for flag in CHROMIUM_FLAGS + ["--user-data-dir=" + cls.profile]:
            options.add_argument(flag)
        cls.driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
        cls.driver.set_page_load_timeout(WAIT)

    @classmethod
    def tearDownClass(cls):
        cls.driver.quit()
        shutil.rmtree(cls.profile, ignore_errors=True)

    # ---- the page

    def open_page(self):
        self.driver.get(self.url)
        WebDriverWait(self.driver, WAIT).until(
            lambda d: d.execute_script("return document.body.dataset.ready") == "true")
        self.canvas = self.driver.find_element(By.ID, "canvas")
        self.box = self.driver.execute_script(
            "const c = arguments[0], r = c.getBoundingClientRect();"
            "return [r.left + c.clientLeft, r.top + c.clientTop];", self.canvas)

    def text(self, element_id):
        return self.driver.execute_script(
            "return document.getElementById(arguments[0]).textContent", element_id)

    def screen(self, q):
        """Viewport pixel of a sketch point."""
        return (int(round(self.box[0] + ORIGIN[0] + q[0])), int(round(self.box[1] + ORIGIN[1] - q[1])))

    def tool(self, name):
        self.driver.find_element(By.ID, "tool-" + name).click()

    def drag(self, a, b, steps=3):
        actions = ActionBuilder(self.driver)
        pointer = actions.pointer_action
        pointer.move_to_location(*self.screen(a))
        pointer.pointer_down()
        for k in range(1, steps + 1):
            t = k / steps
            pointer.move_to_location(*self.screen((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))))
        pointer.pointer_up()
        actions.perform()

    def click(self, q):
        self.drag(q, q, steps=1)

    def wait_reading(self):
        WebDriverWait(self.driver, WAIT).until(
            lambda d: d.execute_script("return document.body.dataset.converted") == "true")

    def draw(self, sketch):
        """Draws a sketch with the mouse, element by element, as a user would."""
        at = {}
        self.tool("landmark")
        for lm in sketch["landmarks"]:
            Select(self.driver.find_element(By.ID, "landmark-name")).select_by_value(lm["name"])
            self.click(lm["at"])
            at[lm["id"]] = lm["at"]
        self.tool("move")
        end = sketch.get("robot", {}).get("at", [0, 0])
        for move in sketch["moves"]:
            for point in move["points"][1:]:
                self.drag(end, point)
                end = point
        self.tool("junction")
        for junction in sketch.get("junctions", []):
            self.click(junction["at"])
        self.tool("notify")
        for notify in sketch.get("notifies", []):
            self.drag(notify["from"], at[notify["landmark"]])
        self.tool("stop")
        for landmark in sketch["stop"]["landmarks"]:
            self.drag(end, at[landmark])
        self.wait_reading()

    def save(self, name):
        path = os.path.join(self.artifacts, name)
        self.assertTrue(self.driver.save_screenshot(path))
        self.assertGreater(os.path.getsize(path), 10000)
        rospy.loginfo("screenshot %s", path)

    # ---- tests

    def test_1_fig2_drawn_with_the_mouse_gives_fig4_on_the_topic(self):
        self.open_page()
        self.draw(self.fig2)
        self.assertEqual(self.text("ril"), self.fig2_ril)
        self.assertEqual(self.text("script"), self.fig4)
        self.assertEqual(self.text("diagnostics"), "")
        # The page's own sketch, as it would save it, reads the same.
        page_sketch = json.loads(self.driver.find_element(By.ID, "json").get_attribute("value"))
        self.assertEqual(len(page_sketch["moves"]), 3)
        self.assertEqual(len(page_sketch["notifies"]), 8)
        self.save("sketch_page_fig2.png")
        send = self.driver.find_element(By.ID, "send")
        self.assertTrue(send.is_enabled())
        send.click()
        WebDriverWait(self.driver, WAIT).until(
            lambda d: d.execute_script("return document.body.dataset.sent") == "true")
        self.assertIn("sent to /ril/route", self.text("status"))
        with self.cond:
            self.cond.wait_for(lambda: any(r.text == self.fig2_ril for r in self.routes), WAIT)
            route = next((r for r in self.routes if r.text == self.fig2_ril), None)
        self.assertIsNotNone(route, "no /ril/symbolic_route for the sent sketch")
        self.assertTrue(route.executable)
        self.assertEqual(route.script, self.fig4)
        self.assertEqual(len(route.actions), 18)
        self.save("sketch_page_fig2_sent.png")

    def test_2_a_wrong_drawing_is_diagnosed_and_not_sent(self):
        self.open_page()
        sketch = {
            "landmarks": [{"id": "th", "name": "TownHall", "at": [-60, 40]},
                          {"id": "lidl", "name": "Lidl", "at": [170, 240]}],
            # The second line leaves at 45 degrees: neither straight on nor a right angle.
            "moves": [{"points": [[0, 0], [0, 120]]}, {"points": [[0, 120], [120, 240]]}],
            "notifies": [{"from": [0, 0], "landmark": "th"}],
            "stop": {"landmarks": ["lidl"]},
        }
        self.draw(sketch)
        diagnostics = self.text("diagnostics")
        self.assertIn("turns 45 degrees right", diagnostics)
        self.assertIn("no turn read", diagnostics)
        self.assertFalse(self.driver.find_element(By.ID, "send").is_enabled())
        self.save("sketch_page_wrong_turn.png")
        # Undo the stop, the notify and the wrong line; draw a right angle instead.
        for _ in range(3):
            self.driver.find_element(By.ID, "undo").click()
        self.wait_reading()
        page_sketch = json.loads(self.driver.find_element(By.ID, "json").get_attribute("value"))
        self.assertEqual((len(page_sketch["moves"]), len(page_sketch["notifies"])), (1, 0), page_sketch)
        self.tool("move")
        self.drag([0, 120], [170, 120])
        self.tool("notify")
        self.drag([0, 0], [-60, 40])
        self.tool("stop")
        self.drag([170, 120], [170, 240])
        self.wait_reading()
        try:
            WebDriverWait(self.driver, WAIT).until(
                lambda d: d.execute_script("return document.body.dataset.readable") == "true")
        except TimeoutException:
            self.fail("not readable: " + self.text("diagnostics"))
        self.assertEqual(self.text("ril"), "$START(LEFT, TownHall)\n$GO(FORWARD)\n$TURN(RIGHT)\n"
                                           "$GO(FORWARD)\n$STOP(LEFT, Lidl)\n")

    def test_3_the_server_offers_the_lexicon_and_refuses_foreign_posts(self):
        with urllib.request.urlopen(self.url + "api/lexicon", timeout=WAIT) as reply:
            lexicon = json.load(reply)
        names = [lm["name"] for lm in lexicon["landmarks"]]
        for name in ("TownHall", "KarStadt", "Lidl", "BurgerKing", "Parking", "RailwayStation",
                     "McDonalds", "CrossRoads"):
            self.assertIn(name, names)
        self.assertEqual(lexicon["route_topic"], "/ril/route")
        body = json.dumps(self.fig2).encode()
        form = urllib.request.Request(self.url + "api/send", data=body,
                                      headers={"Content-Type": "text/plain"})
        with self.assertRaises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(form, timeout=WAIT)
        self.assertEqual(refused.exception.code, 415)
        with self.assertRaises(urllib.error.HTTPError) as missing:
            urllib.request.urlopen(self.url + "nowhere", timeout=WAIT)
        self.assertEqual(missing.exception.code, 404)
        ok = urllib.request.Request(self.url + "api/convert", data=b"{not json",
                                    headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(ok, timeout=WAIT) as reply:
            reading = json.load(reply)
        self.assertFalse(reading["readable"])
        self.assertIn("not JSON", reading["diagnostics"][0]["message"])
        self.assertEqual(reading["diagnostics"][0]["line"], 1)


if __name__ == "__main__":
    rostest.rosrun("ril_system_tests", "sketch_page", SketchPageTest)
